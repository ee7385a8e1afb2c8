// Brings a planner's map and endpoints to a snapshot of the same size cell by cell, so a run
// on it keeps going: walls first freed, then the endpoints moved, then walls blocked, then
// the terrain of the free cells (an endpoint never lands on a wall on the way). Undo and
// redo restore the page's planner this way, and a colony's worker takes the page's map so.

/**
 * Restores `planner` to `snap` (`{cells, costs, start, goal}`: walls, the terrain or null,
 * `[x, y]` each); returns the cells changed.
 */
export function restoreMap(planner, snap) {
  const cur = planner.cells();
  const w = planner.width;
  const differ = [];
  for (let i = 0; i < snap.cells.length; i++) if (cur[i] !== snap.cells[i]) differ.push(i);
  let changed = 0;
  for (const i of differ) if (!snap.cells[i]) changed += planner.setCell(i % w, Math.floor(i / w), false) ? 1 : 0;
  planner.setStart(...snap.start);
  planner.setGoal(...snap.goal);
  for (const i of differ) if (snap.cells[i]) changed += planner.setCell(i % w, Math.floor(i / w), true) ? 1 : 0;
  // A copy: painting may move or drop the costs the view looks at.
  const view = planner.costs();
  const now = view && Uint8Array.from(view);
  const cost = (costs, i) => (costs ? costs[i] : 1);
  for (let i = 0; i < snap.cells.length; i++) {
    if (snap.cells[i] || cost(now, i) === cost(snap.costs, i)) continue;
    const x = i % w, y = Math.floor(i / w);
    changed += planner.paintCostLine(x, y, x, y, cost(snap.costs, i));
  }
  return changed;
}
