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

function digitMask(size, digit) {
  const mask = document.createElement('canvas');
  mask.width = size;
  mask.height = size;
  const g = mask.getContext('2d');
  g.fillStyle = '#000';
  g.textAlign = 'center';
  g.textBaseline = 'middle';
  g.font = `bold ${Math.round(size * 0.62)}px sans-serif`;
  g.fillText(String(digit), size / 2, size / 2 + size * 0.03);
  const data = g.getImageData(0, 0, size, size).data;
  return (x, y) => {
    const xi = Math.min(size - 1, Math.max(0, Math.round(x)));
    const yi = Math.min(size - 1, Math.max(0, Math.round(y)));
    return data[(yi * size + xi) * 4 + 3] > 100;
  };
}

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
  const dots = [];
  g.clearRect(0, 0, size, size);
  for (let tries = 0; tries < 6000 && dots.length < 900; tries += 1) {
    const r = size * (0.008 + random() * 0.018);
    const angle = random() * Math.PI * 2;
    const distance = Math.sqrt(random()) * (radius - r);
    const x = centre + Math.cos(angle) * distance;
    const y = centre + Math.sin(angle) * distance;
    if (dots.some((d) => (d.x - x) ** 2 + (d.y - y) ** 2 < (d.r + r + 1) ** 2)) continue;
    dots.push({ x, y, r });
    const palette = onFigure(x, y) ? figure : ground;
    const colour = palette[Math.floor(random() * palette.length)];
    g.fillStyle = shade(colour, (random() * 2 - 1) * jitter);
    g.beginPath();
    g.arc(x, y, r, 0, Math.PI * 2);
    g.fill();
  }
}
