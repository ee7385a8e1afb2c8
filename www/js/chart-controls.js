// The charts' controls: best / L, a log axis (both kept in this browser, `chartOptions`),
// and Clear, which forgets the previous run's faded curves. The page's chart and the
// variants' chart plot with the same options.

import { chartOptions, setChartOption } from './chart.js';
import { $ } from './view.js';

/** `world`: the page's run (its previous run); `redraw`: draws both charts again. */
export function bindChartControls({ world, redraw }) {
  for (const [id, name] of [['chart-ratio', 'ratio'], ['chart-log', 'log']]) {
    const box = $(id);
    box.checked = chartOptions[name];
    box.addEventListener('change', () => {
      setChartOption(name, box.checked);
      redraw();
    });
  }
  const clear = $('chart-clear');
  clear.addEventListener('click', () => {
    world.clearPrevious();
    redraw();
  });
  // Clear is there while there is a previous run to clear (disabled, not hidden: nothing moves).
  return () => { clear.disabled = !world.previous; };
}
