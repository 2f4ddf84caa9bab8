// Reads a colour plate as a person with normal colour vision would, from the
// dots the View carries (the View has no digit: server/phases/colour_plates.hpp):
// the dots fall into two hue groups (lightness is jittered, hue is not), and
// the digit is the one whose shape one group fills best. The shapes are the
// 5 x 7 font of server/phases/plate_digits.cpp, placed the same way.
const GLYPHS = [
  null,
  ['..#..', '.##..', '..#..', '..#..', '..#..', '..#..', '.###.'],
  ['.###.', '#...#', '....#', '...#.', '..#..', '.#...', '#####'],
  ['#####', '...#.', '..#..', '...#.', '....#', '#...#', '.###.'],
  ['...#.', '..##.', '.#.#.', '#..#.', '#####', '...#.', '...#.'],
  ['#####', '#....', '####.', '....#', '....#', '#...#', '.###.'],
  ['..##.', '.#...', '#....', '####.', '#...#', '#...#', '.###.'],
  ['#####', '....#', '...#.', '..#..', '.#...', '.#...', '.#...'],
  ['.###.', '#...#', '#...#', '.###.', '#...#', '#...#', '.###.'],
  ['.###.', '#...#', '#...#', '.####', '....#', '...#.', '.##..'],
];
const UNITS = 1000;
const CELL = 620 / 7;
const LEFT = (UNITS - 5 * CELL) / 2;
const TOP = (UNITS - 7 * CELL) / 2 + 30;

function onDigit(digit, x, y) {
  const column = Math.floor((x - LEFT) / CELL);
  const row = Math.floor((y - TOP) / CELL);
  if (column < 0 || column >= 5 || row < 0 || row >= 7) return false;
  return GLYPHS[digit][row][column] === '#';
}

function chroma(hex) {
  const n = parseInt(String(hex).slice(1), 16) || 0;
  const [r, g, b] = [(n >> 16) & 255, (n >> 8) & 255, n & 255];
  return [r - g, b - g];
}

const dist2 = (a, b) => (a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2;

function hueGroups(hues) {
  let centres = [hues[0], hues[1]];
  let widest = -1;
  for (let i = 0; i < hues.length; i += 1) {
    for (let j = i + 1; j < hues.length; j += 1) {
      const d = dist2(hues[i], hues[j]);
      if (d > widest) { widest = d; centres = [hues[i], hues[j]]; }
    }
  }
  let groups = [];
  for (let round = 0; round < 10; round += 1) {
    groups = hues.map((h) => (dist2(h, centres[1]) < dist2(h, centres[0]) ? 1 : 0));
    centres = [0, 1].map((k) => {
      const members = hues.filter((_, i) => groups[i] === k);
      if (!members.length) return centres[k];
      return [0, 1].map((axis) => members.reduce((s, m) => s + m[axis], 0) / members.length);
    });
  }
  return groups;
}

// The digit (as the choice text) the plate shows, or 'nothing'.
export function readPlate(plate) {
  const scale = UNITS / (Number(plate.size) || UNITS);
  const groups = hueGroups(plate.colours.map(chroma));
  let best = 'nothing';
  let bestFit = 0;
  for (let digit = 1; digit <= 9; digit += 1) {
    for (const figure of [0, 1]) {
      let agree = 0;
      for (const [x, y, , c] of plate.dots) {
        if ((groups[c] === figure) === onDigit(digit, x * scale, y * scale)) agree += 1;
      }
      const fit = agree / plate.dots.length;
      if (fit > bestFit) { bestFit = fit; best = String(digit); }
    }
  }
  return bestFit >= 0.95 ? best : 'nothing';
}
