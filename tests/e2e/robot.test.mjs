// The page with a ROS map: the shipped maps/lab.yaml and its image opened together (and the
// YAML first, then the image it names), a robot radius and a turn limit set in the
// parameter form, the closed cells tinted, both colonies run to the end and keep to both, and the path exported in metres (CSV and a
// nav_msgs/Path) one row per path cell; a cut image is refused and the map kept.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { serve } from './server.mjs';
import { launch } from './browser.mjs';
import { afterLoad, afterSave, alertOf, untilState } from './hooks.mjs';
import { opener, text, drag } from './page-kit.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const root = join(here, '..', '..');
const dist = join(root, 'dist');
const lab = {
  yaml: { name: 'lab.yaml', mimeType: 'text/yaml', buffer: readFileSync(join(root, 'maps', 'lab.yaml')) },
  pgm: { name: 'lab.pgm', mimeType: 'image/x-portable-graymap', buffer: readFileSync(join(root, 'maps', 'lab.pgm')) },
};
/** The run's length: it finishes by itself. */
const RUN = 12;

let server;
const at = {};
const { fresh } = opener(at);

before(async () => {
  ({ server, url: at.url } = await serve(dist));
  at.ctx = await launch();
});

after(async () => {
  await at.ctx?.close();
  server?.close();
});

const status = (page) => text(page, 'status');
const openFiles = (page, files) => afterLoad(page, () => page.setInputFiles('[data-testid=file]', files));

/** Downloads what clicking `testid` saves; resolves to its text. */
async function downloadedText(page, testid) {
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click(`[data-testid=${testid}]`)]);
  return readFileSync(await dl.path(), 'utf8');
}

/** The largest turn of a path of cell indices on a map `w` wide, in units of 45 degrees. */
function largestTurn(path, w) {
  const dirs = [];
  for (let k = 1; k < path.length; k++) {
    dirs.push(Math.atan2(Math.floor(path[k] / w) - Math.floor(path[k - 1] / w), (path[k] % w) - (path[k - 1] % w)));
  }
  let most = 0;
  for (let k = 1; k < dirs.length; k++) {
    let d = Math.abs(dirs[k] - dirs[k - 1]);
    if (d > Math.PI) d = 2 * Math.PI - d;
    most = Math.max(most, Math.round(d / (Math.PI / 4)));
  }
  return most;
}

test('a ROS map opens with its image, runs both colonies under a turn limit and exports the path in metres', async () => {
  const page = await fresh();
  // Both files together.
  await openFiles(page, [lab.yaml, lab.pgm]);
  assert.match(await status(page), /^Opened lab\.yaml and lab\.pgm \(160x100, 0\.05 m a cell; \d+ unknown cells as walls\)/);
  assert.deepEqual(await page.evaluate(() => jpiacoPage.world.placement()), { resolution: 0.05, origin: [-1, -0.5, 0] });

  // A robot of radius 20 cm through the form's metres field (shown on a map with a
  // resolution): 4 cells at 5 cm a cell. The cells within it of a wall are closed and
  // tinted (light orange) on the board, the walls stay as painted.
  const walls = () => page.evaluate(() => jpiacoPage.world.cells().reduce((a, b) => a + b, 0));
  const painted = await walls();
  assert.equal(await page.isVisible('#param-robotRadius-m'), true, 'a ROS map shows the radius in metres');
  await afterSave(page, async () => {
    await page.fill('#param-robotRadius-m', '0.2');
    await page.dispatchEvent('#param-robotRadius-m', 'change');
  });
  assert.equal(await page.inputValue('#param-robotRadius'), '4', '0.2 m is 4 cells');
  assert.equal(await page.evaluate(() => jpiacoPage.world.params().robotRadius), 4);
  const closed = await page.evaluate(() => Array.from(jpiacoPage.world.views.jpiaco.closedCells()));
  assert.ok(closed.reduce((a, b) => a + b, 0) > 1000, 'the walls close a band of cells');
  assert.equal(closed[30 * 160 + 7], 1, '(7,30), 2 cells from the wall at (5,30), is closed');
  assert.equal(closed[30 * 160 + 20], 0, '(20,30) is open');
  assert.equal(await walls(), painted, 'the painted walls stay as painted');
  // S, on the free cell nearest the corner, is now closed: the page says so, by name.
  assert.deepEqual(await page.evaluate(() => jpiacoPage.world.start()), [6, 6]);
  assert.match(await alertOf(page, 'error'), /start \(6,6\) is free, but a robot of radius 4\.00 cells cannot stand on it/);
  // S and G dragged where the robot stands.
  await afterSave(page, () => drag(page, 'grid', [6, 6], [20, 30], 6));
  const g = await page.evaluate(() => jpiacoPage.world.goal());
  await afterSave(page, () => drag(page, 'grid', g, [80, 80], 6));
  assert.deepEqual(await page.evaluate(() => [jpiacoPage.world.start(), jpiacoPage.world.goal()]), [[20, 30], [80, 80]]);
  // The board's next frame shows it: the pixel at a closed cell's centre is the tint.
  await page.waitForFunction(([x, y]) => {
    const c = document.getElementById('grid');
    const d = c.getContext('2d').getImageData(Math.floor(((x + 0.5) / 160) * c.width), Math.floor(((y + 0.5) / 100) * c.height), 1, 1).data;
    return d[0] === 250 && d[1] === 208 && d[2] === 160;
  }, [7, 45]);

  // A turn limit of 90 degrees through the form: the optimum is the limited one.
  await afterSave(page, async () => {
    await page.fill('#param-maxTurn', '90');
    await page.dispatchEvent('#param-maxTurn', 'change');
  });
  assert.equal(await page.evaluate(() => jpiacoPage.world.jps.algo), 'turn-limited');
  await afterSave(page, async () => {
    await page.fill('#param-iterations', String(RUN));
    await page.dispatchEvent('#param-iterations', 'change');
  });
  await page.evaluate(() => jpiacoPage.setSpeed(61));
  await page.click('[data-testid=play]');
  await untilState(page, 'finished');
  const bests = await page.evaluate(() => jpiacoPage.world.names.map((n) => Array.from(jpiacoPage.world.views[n].bestPath())));
  assert.equal(bests.length, 2, 'both boards');
  for (const best of bests) {
    assert.ok(best.length > 0, 'each colony found a path');
    assert.ok(largestTurn(best, 160) <= 2, 'no step turns past 90 degrees');
    assert.ok(best.every((c) => closed[c] === 0), 'no path cell is closed to the robot');
  }

  // The exports: one row (one pose) per cell of JPIACO's best path.
  const path = bests[bests.length - 1];
  const csv = (await downloadedText(page, 'export-world-csv')).trim().split('\n');
  assert.equal(csv[0], 'col,row,x_m,y_m,yaw_rad');
  assert.equal(csv.length - 1, path.length, 'one row per path cell');
  const [col, row, x, y] = csv[1].split(',').map(Number);
  assert.deepEqual([col, row], [path[0] % 160, Math.floor(path[0] / 160)]);
  assert.ok(Math.abs(x - (-1 + (col + 0.5) * 0.05)) < 1e-9 && Math.abs(y - (-0.5 + (99 - row + 0.5) * 0.05)) < 1e-9, csv[1]);
  const msg = JSON.parse(await downloadedText(page, 'export-world-path'));
  assert.equal(msg.header.frame_id, 'map');
  assert.equal(msg.poses.length, path.length);
  const q = msg.poses[0].pose.orientation;
  assert.ok(Math.abs(q.z * q.z + q.w * q.w - 1) < 1e-9, 'a unit quaternion');

  // The run report carries the placement and JPIACO's best path in metres.
  const report = JSON.parse(await page.evaluate(() => jpiacoPage.world.runReport()));
  assert.deepEqual(report.placement, { resolution: 0.05, origin: [-1, -0.5, 0] });
  const jp = report.best.find((b) => b.board === 'jpiaco');
  assert.equal(jp.world.length, jp.path.length, 'one pose per cell of the best path');
  assert.deepEqual(jp.world[0].slice(0, 2).map((v) => Math.round(v * 1e9) / 1e9), [-1 + 20.5 * 0.05, -0.5 + (99 - 30 + 0.5) * 0.05].map((v) => Math.round(v * 1e9) / 1e9));

  // nav2's safety margin, 0.4 m through its metres field: the cells near the walls cost
  // more on the robot's map (the boards draw that map's costs).
  await afterSave(page, async () => {
    await page.fill('#param-inflationRadius-m', '0.4');
    await page.dispatchEvent('#param-inflationRadius-m', 'change');
  });
  assert.equal(await page.evaluate(() => jpiacoPage.world.params().inflationRadius), 8);
  // Its decay per metre, as nav2 gives it: the default 0.5 a cell is nav2's 10 per metre here.
  assert.equal(await page.inputValue('#param-costScaling-m'), '10');
  await afterSave(page, async () => {
    await page.fill('#param-costScaling-m', '20');
    await page.dispatchEvent('#param-costScaling-m', 'change');
  });
  assert.equal(await page.evaluate(() => jpiacoPage.world.params().costScaling), 1);
  assert.equal(await page.inputValue('#param-costScaling'), '1');
  assert.equal(await page.evaluate(() => jpiacoPage.world.jps.found), true);
  const margin = await page.evaluate(() => Array.from(jpiacoPage.world.views.jpiaco.costs()));
  // nav2's decay at most 5 cells out, 1 past the robot: 1 + round(8 * floor(252 e^-0.5) / 252) = 6.
  assert.ok(Math.max(...margin) >= 6, 'the open cells nearest a wall cost the most');
  assert.ok(margin.every((c, i) => c === 1 || closed[i] === 0), 'a closed cell has no cost of its own');
  assert.equal(await page.evaluate(() => jpiacoPage.world.cells().reduce((a, b) => a + b, 0)), painted, 'the painted map is as painted');

  // A reload keeps the map in metres (the saved link carries the placement).
  await page.reload();
  await page.waitForSelector('body[data-ready=true]');
  assert.deepEqual(await page.evaluate(() => jpiacoPage.world.placement()), { resolution: 0.05, origin: [-1, -0.5, 0] });
  assert.equal(await page.inputValue('#param-robotRadius-m'), '0.2');
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('a ROS YAML opened alone asks for its image, takes it next, and a cut image keeps the map', async () => {
  const page = await fresh();
  // Not a ROS map: no radius in metres, and the path in metres is refused by name.
  assert.equal(await page.isVisible('#param-robotRadius-m'), false);
  await page.click('[data-testid=export-world-csv]');
  assert.match(await alertOf(page, 'export'), /needs a ROS map/);
  await openFiles(page, [lab.yaml]);
  assert.match(await status(page), /lab\.yaml names the image lab\.pgm: open it next/);
  await openFiles(page, [lab.pgm]);
  assert.match(await status(page), /^Opened lab\.yaml and lab\.pgm \(160x100/);

  // A cut image: refused, naming it, and the lab map stays.
  const cut = { ...lab.pgm, buffer: lab.pgm.buffer.subarray(0, 400) };
  await openFiles(page, [lab.yaml, cut]);
  assert.match(await alertOf(page, 'file'), /lab\.pgm: .*cut short.*The current map is kept/);
  assert.equal(await page.evaluate(() => jpiacoPage.world.width()), 160);

  // Unknown cells free: the unexplored room opens (fewer walls than before).
  const walls = () => page.evaluate(() => jpiacoPage.world.cells().reduce((a, b) => a + b, 0));
  const before = await walls();
  await page.check('[data-testid=ros-unknown-free]');
  await openFiles(page, [lab.yaml, lab.pgm]);
  assert.match(await status(page), /unknown cells free\)/);
  assert.ok((await walls()) < before);

  // Saved back as a ROS map: the YAML names the image and keeps the placement.
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click('[data-testid=download-ros]')]);
  assert.equal(dl.suggestedFilename(), 'jpiaco.yaml');
  const yaml = readFileSync(await dl.path(), 'utf8');
  assert.match(yaml, /image: jpiaco\.pgm/);
  assert.match(yaml, /resolution: 0\.05/);
  assert.match(yaml, /origin: \[-1\.0, -0\.5, 0\.0\]/);
  assert.deepEqual(page.errors, []);
  await page.close();
});
