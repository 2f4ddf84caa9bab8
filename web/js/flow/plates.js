// Draws one procedurally generated pseudo-isochromatic plate on a canvas
// from the server's plate (server/flow/colour_plates.hpp): dots packed in a
// disc from the plate's layout seed; a dot is figure when its centre falls on
// the digit's mask, ground otherwise; each dot's lightness is jittered so
// brightness gives no cue. The same plate always draws the same dots.

// A small seeded generator (mulberry32) fed from the decimal layout seed.
function generator(seedText) {
  let seed = 0;
  for (const ch of String(seedText)) seed = (Math.imul(seed, 31) + ch.charCodeAt(0)) >>> 0;
  return () => {
    seed = (seed + 0x6d2b79f5) >>> 0;
    let t = seed;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

function hexToRgb(hex) {
  const m = /^#?([0-9a-f]{6})$/i.exec(String(hex));
  const n = m ? parseInt(m[1], 16) : 0;
  return [(n >> 16) & 255, (n >> 8) & 255, n & 255];
}

// Shift a colour's lightness by `delta` (-1..1 of full scale), keeping hue.
function shade(hex, delta) {
  const [r, g, b] = hexToRgb(hex);
  const move = (c) => Math.round(Math.min(255, Math.max(0, c + delta * 255)));
  return `rgb(${move(r)}, ${move(g)}, ${move(b)})`;
}

// The digit's mask: a bold face filling most of the plate, so each stroke
// is several dots wide while the counters (the holes of 6, 8, 9) stay open.
function digitMask(size, digit) {
  const mask = document.createElement('canvas');
  mask.width = size;
  mask.height = size;
  const g = mask.getContext('2d', { willReadFrequently: true });
  g.fillStyle = '#000';
  g.textAlign = 'center';
  g.textBaseline = 'middle';
  g.font = `bold ${Math.round(size * 0.72)}px "DejaVu Sans", Arial, sans-serif`;
  g.fillText(String(digit), size / 2, size / 2 + size * 0.035);
  const data = g.getImageData(0, 0, size, size).data;
  return (x, y) => {
    const xi = Math.min(size - 1, Math.max(0, Math.round(x)));
    const yi = Math.min(size - 1, Math.max(0, Math.round(y)));
    return data[(yi * size + xi) * 4 + 3] > 100;
  };
}

// Dots packed without overlap; a coarse grid keeps the overlap test local.
function packer(size, maxRadius) {
  const cell = maxRadius * 2 + 2;
  const columns = Math.ceil(size / cell) + 1;
  const grid = new Map();
  return {
    fits(x, y, r) {
      const cx = Math.floor(x / cell);
      const cy = Math.floor(y / cell);
      for (let i = cx - 1; i <= cx + 1; i += 1) {
        for (let j = cy - 1; j <= cy + 1; j += 1) {
          for (const d of grid.get(j * columns + i) ?? []) {
            if ((d.x - x) ** 2 + (d.y - y) ** 2 < (d.r + r + 1) ** 2) return false;
          }
        }
      }
      return true;
    },
    add(dot) {
      const key = Math.floor(dot.y / cell) * columns + Math.floor(dot.x / cell);
      if (!grid.has(key)) grid.set(key, []);
      grid.get(key).push(dot);
    },
  };
}

// Draws the plate into the canvas's backing store (its width in device
// pixels); the layout is in units of the plate, so any size gives the same
// picture.
export function drawPlate(canvas, plate) {
  const size = canvas.width;
  const g = canvas.getContext('2d');
  const random = generator(plate.layout_seed);
  const onFigure = digitMask(size, plate.digit);
  const centre = size / 2;
  const radius = size / 2 - 2;
  const jitter = Number(plate.jitter) || 0;
  const figure = plate.figure?.length ? plate.figure : ['#000000'];
  const ground = plate.ground?.length ? plate.ground : ['#ffffff'];
  const minR = size * 0.005;
  const maxR = size * 0.014;
  const dots = packer(size, maxR);
  g.clearRect(0, 0, size, size);
  let placed = 0;
  for (let tries = 0; tries < 30000 && placed < 3200; tries += 1) {
    const r = minR + random() * (maxR - minR);
    const angle = random() * Math.PI * 2;
    const distance = Math.sqrt(random()) * (radius - r);
    const x = centre + Math.cos(angle) * distance;
    const y = centre + Math.sin(angle) * distance;
    if (!dots.fits(x, y, r)) continue;
    dots.add({ x, y, r });
    placed += 1;
    const palette = onFigure(x, y) ? figure : ground;
    const colour = palette[Math.floor(random() * palette.length)];
    g.fillStyle = shade(colour, (random() * 2 - 1) * jitter);
    g.beginPath();
    g.arc(x, y, r, 0, Math.PI * 2);
    g.fill();
  }
}
