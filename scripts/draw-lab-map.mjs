#!/usr/bin/env node
// Draws maps/lab.pgm and maps/lab.yaml, the ROS map shipped with jpiaco: an 8 m x 5 m floor
// of six rooms off a corridor, at 5 cm a cell, in the colours ROS's map_saver writes (0 a
// wall, 254 free, 205 unknown). Outside the building, and one room the robot never entered,
// are unknown, as after a SLAM run. Doors are 60 cm wide, so a robot of radius 20 cm passes.
//   node scripts/draw-lab-map.mjs
import { writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const W = 160, H = 100;
const [WALL, FREE, UNKNOWN] = [0, 254, 205];
const px = new Uint8Array(W * H).fill(UNKNOWN);
/** Fills the cells x0..x1, y0..y1 (inclusive) with `v`. */
const fill = (x0, y0, x1, y1, v) => {
  for (let y = y0; y <= y1; y++) for (let x = x0; x <= x1; x++) px[y * W + x] = v;
};

fill(4, 4, 155, 95, WALL); // the outer walls, 2 cells thick
fill(6, 6, 153, 93, FREE);
fill(6, 40, 153, 41, WALL); // the corridor's walls
fill(6, 58, 153, 59, WALL);
for (const x of [50, 104]) {
  fill(x, 6, x + 1, 39, WALL); // walls between rooms
  fill(x, 60, x + 1, 93, WALL);
}
for (const x of [22, 72, 124]) {
  fill(x, 40, x + 11, 41, FREE); // doors, 12 cells (60 cm)
  fill(x, 58, x + 11, 59, FREE);
}
// Desks and a cupboard.
fill(12, 14, 30, 20, WALL);
fill(60, 12, 64, 32, WALL);
fill(84, 22, 96, 26, WALL);
fill(112, 10, 146, 13, WALL);
fill(14, 72, 18, 88, WALL);
fill(62, 70, 92, 74, WALL);
// The room behind the last door was never seen: its inside is unknown.
fill(106, 62, 153, 93, UNKNOWN);
fill(124, 60, 135, 61, FREE);

const here = dirname(fileURLToPath(import.meta.url));
const maps = join(here, '..', 'maps');
const header = Buffer.from(`P5\n# maps/lab.pgm: drawn by scripts/draw-lab-map.mjs\n${W} ${H}\n255\n`);
writeFileSync(join(maps, 'lab.pgm'), Buffer.concat([header, Buffer.from(px)]));
writeFileSync(join(maps, 'lab.yaml'), [
  'image: lab.pgm',
  'mode: trinary',
  'resolution: 0.05',
  'origin: [-1.0, -0.5, 0.0]',
  'negate: 0',
  'occupied_thresh: 0.65',
  'free_thresh: 0.196',
  '',
].join('\n'));
console.log('wrote maps/lab.pgm and maps/lab.yaml');
