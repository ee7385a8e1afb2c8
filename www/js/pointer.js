// Painting and dragging with pointer events (mouse, pen and touch alike). A stroke that
// starts on a free cell paints walls, one that starts on a wall erases; with the terrain
// brush it paints the chosen cost on the free cells it crosses; starting on S or G drags
// that marker. Consecutive pointer positions are joined by paintLine, so a fast drag
// leaves no gaps. While `hooks.pick` takes a click (the "Explain a move" panel is open), a
// press picks the cell instead of painting. From the keyboard, a focused board has a cursor
// cell: the arrow keys move it, Enter toggles its wall as a one-cell stroke; Enter on S or G
// picks the marker up, the arrows carry it, Enter puts it down (a one-move stroke, undone as
// one) and Escape puts it back. Space stays the page's play / pause.

export function attachPointer(board, world, hooks) {
  const canvas = board.canvas;
  let mode = null;
  let last = null;

  canvas.addEventListener('pointerdown', (ev) => {
    const cell = board.cellAt(ev);
    if (!cell || ev.button > 0) return;
    ev.preventDefault();
    const [x, y] = cell;
    if (hooks.pick && hooks.pick(x, y)) return;
    const [sx, sy] = world.start();
    const [gx, gy] = world.goal();
    if (x === sx && y === sy) mode = 'start';
    else if (x === gx && y === gy) mode = 'goal';
    else mode = strokeMode(x, y);
    canvas.setPointerCapture(ev.pointerId);
    hooks.begin(mode);
    last = cell;
    apply(cell);
  });

  canvas.addEventListener('pointermove', (ev) => {
    const cell = board.cellAt(ev);
    if (cell && hooks.hover) hooks.hover(cell[0], cell[1]);
    if (!mode) return;
    if (!cell || (last && cell[0] === last[0] && cell[1] === last[1])) return;
    apply(cell);
    last = cell;
  });

  const end = (ev) => {
    if (!mode) return;
    if (canvas.hasPointerCapture(ev.pointerId)) canvas.releasePointerCapture(ev.pointerId);
    const was = mode;
    mode = null;
    last = null;
    hooks.end(was);
  };
  canvas.addEventListener('pointerup', end);
  canvas.addEventListener('pointercancel', end);

  // ---- the keyboard cursor ----
  canvas.tabIndex = 0;
  canvas.addEventListener('focus', () => {
    if (!board.cursor) board.cursor = world.start();
    hooks.hover(...board.cursor);
    hooks.redraw();
  });
  canvas.addEventListener('blur', () => {
    board.cursor = null;
    board.carrying = null;
    hooks.redraw();
  });
  const MOVES = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] };
  const LETTER = { start: 'S', goal: 'G' };
  /** The cursor's readout, with what a carried marker would do there. */
  const readout = (x, y) => {
    const m = board.carrying;
    if (!m) return hooks.hover(x, y);
    const free = world.cells()[y * world.width() + x] === 0;
    hooks.hover(x, y, free
      ? `Carrying ${LETTER[m]}: Enter puts it down here, Escape puts it back.`
      : `Carrying ${LETTER[m]}: it cannot go on a wall; move it with the arrow keys, Escape puts it back.`);
  };
  canvas.addEventListener('keydown', (ev) => {
    const move = MOVES[ev.key];
    if (ev.key === 'Escape' && board.carrying) {
      const m = board.carrying;
      board.carrying = null;
      ev.preventDefault();
      ev.stopPropagation();
      hooks.hover(...(board.cursor || world.start()), `${LETTER[m]} stays where it was.`);
      hooks.redraw();
      return;
    }
    if (!move && ev.key !== 'Enter') return;
    // The board's own keys: not the page's (→ steps the run) while it has focus. Space is
    // left to the page: it plays and pauses wherever the focus is.
    ev.preventDefault();
    ev.stopPropagation();
    const [x, y] = board.cursor || world.start();
    if (move) {
      const step = ev.shiftKey ? 5 : 1;
      board.cursor = [Math.min(Math.max(x + move[0] * step, 0), world.width() - 1), Math.min(Math.max(y + move[1] * step, 0), world.height() - 1)];
      readout(...board.cursor);
      hooks.redraw();
      return;
    }
    if (hooks.pick && hooks.pick(x, y)) return;
    if (board.carrying) {
      // Put the marker down: one move of it, a stroke of its own (undone as one).
      if (world.cells()[y * world.width() + x] !== 0) { readout(x, y); return; }
      const was = board.carrying;
      board.carrying = null;
      keyStroke(was, x, y);
      hooks.hover(x, y, `${LETTER[was]} put down at (${x}, ${y}).`);
      hooks.redraw();
      return;
    }
    const [sx, sy] = world.start();
    const [gx, gy] = world.goal();
    if ((x === sx && y === sy) || (x === gx && y === gy)) {
      board.carrying = x === sx && y === sy ? 'start' : 'goal';
      hooks.hover(x, y, `Picked up ${LETTER[board.carrying]}: the arrow keys carry it, Enter puts it down, Escape puts it back.`);
      hooks.redraw();
      return;
    }
    keyStroke(strokeMode(x, y), x, y);
    hooks.hover(x, y);
  });

  /** A one-cell stroke of `what` (a wall, an erase, a marker put down) at (x, y), from a key. */
  function keyStroke(what, x, y) {
    mode = what;
    hooks.begin(mode);
    last = null;
    apply([x, y]);
    mode = null;
    hooks.end(what);
  }

  /** What a stroke from free or blocked cell (x, y) does with the tool chosen. */
  function strokeMode(x, y) {
    const tool = hooks.tool();
    if (tool === 'erase' || tool === 'terrain') return tool;
    return world.cells()[y * world.width() + x] ? 'erase' : 'paint';
  }

  function apply(cell) {
    const [x, y] = cell;
    try {
      const [lx, ly] = last || cell;
      if (mode === 'paint' || mode === 'erase') {
        world.paintLine(lx, ly, x, y, mode === 'paint');
      } else if (mode === 'terrain') {
        world.paintCostLine(lx, ly, x, y, hooks.cost());
      } else if (world.cells()[y * world.width() + x] === 0) {
        // Markers follow the pointer over free cells and wait where it crosses walls.
        if (mode === 'start') world.setStart(x, y); else world.setGoal(x, y);
      }
    } catch (e) {
      hooks.error(e);
    }
    hooks.changed();
  }
}
