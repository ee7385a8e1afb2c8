// Keeps the page state (a share link) in localStorage and in the URL hash: the raw reads
// and writes, and `Saver`, which saves a moment after each change and warns once when
// storage fails.

const KEY = 'jpiaco.state.v1';
const SAVE_DELAY_MS = 300;

/** Saves the link; returns an error message when storage is full or disabled. */
export function save(link) {
  try {
    window.localStorage.setItem(KEY, link);
    return null;
  } catch (e) {
    return `Could not save the map in this browser (${e.name || 'storage error'}); it is kept in the page and the link only.`;
  }
}

/** The saved link, or null; `error` is set when storage cannot be read. */
export function load() {
  try {
    return { link: window.localStorage.getItem(KEY), error: null };
  } catch (e) {
    return { link: null, error: `Saved maps are unavailable in this browser (${e.name || 'storage error'}).` };
  }
}

export function readHash() {
  const h = window.location.hash.slice(1);
  if (!h) return null;
  try {
    return decodeURIComponent(h);
  } catch {
    return h;
  }
}

/**
 * Puts `hash` in the address bar and, where allowed, the page's URL with it on the clipboard;
 * resolves to whether the clipboard took it.
 */
export async function shareHash(hash) {
  writeHash(hash);
  try {
    await navigator.clipboard.writeText(`${location.origin}${location.pathname}#${hash}`);
    return true;
  } catch {
    return false;
  }
}

export function writeHash(link) {
  const url = `${window.location.pathname}${window.location.search}#${link}`;
  window.history.replaceState(null, '', url);
}

/**
 * Saves the world's link (hash and storage) `SAVE_DELAY_MS` after the last change. For
 * tests: body[data-save] is "pending" from a change until its save ran, then "saved" or
 * "failed"; body[data-saves] counts the saves run, body[data-persists] the changes asked
 * to be saved.
 */
export class Saver {
  #world;
  #alerts;
  #timer = null;
  /** A storage warning is up (or was dismissed) and storage has not worked since. */
  #warned = false;

  constructor(world, alerts) {
    this.#world = world;
    this.#alerts = alerts;
  }

  persist() {
    clearTimeout(this.#timer);
    const body = document.body.dataset;
    body.save = 'pending';
    body.persists = String(Number(body.persists || 0) + 1);
    this.#timer = setTimeout(() => this.#save(), SAVE_DELAY_MS);
  }

  /**
   * Runs a save still waiting for its delay now (none waiting: nothing happens), so a link
   * put in the address bar after it (a lesson link) is not replaced by it a moment later.
   */
  flush() {
    if (this.#timer === null) return;
    clearTimeout(this.#timer);
    this.#save();
  }

  /** The save: the link in the address bar and in storage, or the warning why not. */
  #save() {
    this.#timer = null;
    const body = document.body.dataset;
    let err;
    try {
      const link = this.#world.toLink();
      writeHash(link);
      err = save(link);
    } catch (e) {
      // The link could not be made or put in the address bar: say so, and let the next
      // change try again (the save is over either way).
      err = `Could not save the map (${e.message || e}); it is kept in the page.`;
    }
    body.save = err ? 'failed' : 'saved';
    body.saves = String(Number(body.saves || 0) + 1);
    if (!err) {
      this.#warned = false;
      this.#alerts.clear('storage');
    } else {
      // Once until storage works again (a dismissed warning stays dismissed): the map is
      // still in the page and in the link.
      this.warn(err);
    }
  }

  /** Raises the storage alert, unless it was raised since storage last worked. */
  warn(message) {
    if (this.#warned) return;
    this.#warned = true;
    this.#alerts.raise('storage', message);
  }
}
