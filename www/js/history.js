// Undo and redo of map edits, one stroke or marker drag at a time: snapshots of the map and
// endpoints (`World.snapshot`). Kept apart from the run, so a run goes on through them; a
// load of another map (a new map generation) makes the snapshots stale and they are forgotten.

/** Most strokes kept for undo. */
const MAX_UNDO = 200;

export class History {
  #world;
  #onChange;
  #undo = [];
  #redo = [];

  /** `onChange(canUndo, canRedo)`: called whenever either stack changes. */
  constructor(world, onChange) {
    this.#world = world;
    this.#onChange = onChange;
    this.#sync();
  }

  /** Before a stroke: the map as it is now goes on the undo stack; redo is forgotten. */
  record() {
    const now = this.#world.snapshot();
    const undo = this.#undo;
    if (undo.length && undo[undo.length - 1].gen !== now.gen) this.forget();
    undo.push(now);
    if (undo.length > MAX_UNDO) undo.shift();
    this.#redo.length = 0;
    this.#sync();
  }

  /** Takes the last stroke back; returns whether the map changed. */
  undo() { return this.#move(this.#undo, this.#redo); }

  /** Does the last undone stroke again; returns whether the map changed. */
  redo() { return this.#move(this.#redo, this.#undo); }

  /** Drops every snapshot (another map was loaded). */
  forget() {
    this.#undo.length = 0;
    this.#redo.length = 0;
    this.#sync();
  }

  #move(from, to) {
    if (!from.length) return false;
    if (from[from.length - 1].gen !== (this.#world.mapGeneration || 0)) {
      this.forget();
      return false;
    }
    const snap = from.pop();
    to.push(this.#world.snapshot());
    this.#world.restore(snap);
    this.#sync();
    return true;
  }

  #sync() { this.#onChange(this.#undo.length > 0, this.#redo.length > 0); }
}
