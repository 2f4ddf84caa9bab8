// Draws one pseudo-isochromatic plate on a canvas from the dots the server
// laid out (server/flow/colour_plates.hpp): [x, y, r, colour index] in the
// plate's own units (`size` across), each filled with its colour. The page
// never learns the digit: it is only in the picture.

const HEX = /^#[0-9a-f]{6}$/i;

export function drawPlate(canvas, plate) {
  const g = canvas.getContext('2d');
  const units = Number(plate.size) > 0 ? Number(plate.size) : 1000;
  const scale = canvas.width / units;
  const colours = Array.isArray(plate.colours) ? plate.colours : [];
  g.clearRect(0, 0, canvas.width, canvas.height);
  for (const dot of Array.isArray(plate.dots) ? plate.dots : []) {
    if (!Array.isArray(dot) || dot.length < 4) continue;
    const [x, y, r, c] = dot;
    const colour = colours[c];
    g.fillStyle = typeof colour === 'string' && HEX.test(colour) ? colour : '#808080';
    g.beginPath();
    g.arc(x * scale, y * scale, r * scale, 0, Math.PI * 2);
    g.fill();
  }
}
