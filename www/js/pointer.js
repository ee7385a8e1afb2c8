// Painting and dragging with pointer events (mouse, pen and touch alike). A stroke that
// starts on a free cell paints walls, one that starts on a wall erases; starting on S or G
// drags that marker. Consecutive pointer positions are joined by paintLine, so a fast drag
// leaves no gaps. While `hooks.pick` takes a click (the "Explain a move" panel is open), a
// press picks the cell instead of painting.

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
    else if (hooks.tool() === 'erase') mode = 'erase';
    else mode = world.cells()[y * world.width() + x] ? 'erase' : 'paint';
    canvas.setPointerCapture(ev.pointerId);
    hooks.begin(mode);
    last = cell;
    apply(cell);
  });

  canvas.addEventListener('pointermove', (ev) => {
    if (!mode) return;
    const cell = board.cellAt(ev);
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

  function apply(cell) {
    const [x, y] = cell;
    try {
      if (mode === 'paint' || mode === 'erase') {
        const [lx, ly] = last || cell;
        world.paintLine(lx, ly, x, y, mode === 'paint');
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
