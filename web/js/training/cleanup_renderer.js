// Draws the Cleanup world on a canvas: rooms in their colours, walls, doors,
// blocks (chairs and bags) and the dog. Coordinates: x grows east, y grows
// north, so row y is drawn at (height - 1 - y).

const ROOM_COLOURS = {
  red: '#e8b4ae',
  green: '#b5d6b2',
  blue: '#aecbe8',
  yellow: '#efe0a1',
  magenta: '#d9b3dc',
};
const BLOCK_COLOURS = {
  red: '#b3261e',
  green: '#2e7d32',
  blue: '#1f5fa8',
  yellow: '#b08900',
  magenta: '#8e3b92',
};
const WALL = '#4a4f57';
const DOOR = '#f6f5f1';

function inside(rect, x, y) {
  return x >= rect.left && x <= rect.right && y >= rect.bottom && y <= rect.top;
}

function onBorder(rect, x, y) {
  return inside(rect, x, y) && (x === rect.left || x === rect.right || y === rect.bottom || y === rect.top);
}

export class CleanupRenderer {
  constructor(canvas, environment) {
    this.canvas = canvas;
    this.environment = environment;
    this.context = canvas.getContext('2d');
  }

  // Sizes the canvas backing store to its displayed size, so lines stay crisp.
  #fit() {
    const ratio = window.devicePixelRatio || 1;
    const side = Math.round(this.canvas.clientWidth * ratio) || this.canvas.width;
    if (this.canvas.width !== side) {
      this.canvas.width = side;
      this.canvas.height = side;
    }
    const { width, height } = this.environment;
    const cell = side / Math.max(width, height);
    // A grid that is not square is centred in the square canvas.
    return { cell, left: (side - cell * width) / 2, top: (side - cell * height) / 2 };
  }

  // The trainer page's renderer interface (see renderers.js). Cleanup moves
  // are drawn at once: the acknowledged frame is the one that shows them.
  drawState(state) {
    this.draw(state);
  }

  drawStep(step) {
    this.draw(step.state);
  }

  draw(state) {
    const { cell, left, top } = this.#fit();
    const ctx = this.context;
    const { width, height, rooms, doors, blocks } = this.environment;
    const px = (x) => left + x * cell;
    const py = (y) => top + (height - 1 - y) * cell;
    ctx.clearRect(0, 0, this.canvas.width, this.canvas.height);

    for (let y = 0; y < height; y += 1) {
      for (let x = 0; x < width; x += 1) {
        const room = rooms.find((r) => inside(r, x, y));
        if (!room) continue;
        const wall = rooms.some((r) => onBorder(r, x, y)) && !doors.some((d) => inside(d, x, y));
        const door = doors.some((d) => inside(d, x, y));
        ctx.fillStyle = wall ? WALL : door ? DOOR : ROOM_COLOURS[room.color] ?? '#dddddd';
        ctx.fillRect(px(x), py(y), cell, cell);
      }
    }
    // Interiors win over the borders of rooms that share a wall line.
    for (const room of rooms) {
      for (let y = room.bottom + 1; y < room.top; y += 1) {
        for (let x = room.left + 1; x < room.right; x += 1) {
          ctx.fillStyle = ROOM_COLOURS[room.color] ?? '#dddddd';
          ctx.fillRect(px(x), py(y), cell, cell);
        }
      }
    }

    state.blocks.forEach((position, i) => {
      const block = blocks[i];
      drawBlock(ctx, block, px(position.x), py(position.y), cell);
    });
    drawDog(ctx, px(state.agent.x), py(state.agent.y), cell, state.agent.direction);
  }
}

function drawBlock(ctx, block, x, y, cell) {
  const colour = BLOCK_COLOURS[block.color] ?? '#555555';
  const m = cell * 0.18;
  ctx.fillStyle = colour;
  ctx.strokeStyle = '#1f2328';
  ctx.lineWidth = Math.max(1, cell * 0.04);
  if (block.shape === 'chair') {
    // Seat, back and legs.
    ctx.fillRect(x + m, y + cell * 0.5, cell - 2 * m, cell * 0.14);
    ctx.fillRect(x + m, y + m, cell * 0.14, cell * 0.5);
    ctx.fillRect(x + m, y + cell * 0.5, cell * 0.1, cell * 0.32);
    ctx.fillRect(x + cell - m - cell * 0.1, y + cell * 0.5, cell * 0.1, cell * 0.32);
  } else {
    // A bag: rounded body with a handle.
    ctx.beginPath();
    ctx.roundRect(x + m, y + cell * 0.35, cell - 2 * m, cell * 0.5, cell * 0.1);
    ctx.fill();
    ctx.stroke();
    ctx.beginPath();
    ctx.arc(x + cell / 2, y + cell * 0.35, cell * 0.16, Math.PI, 0);
    ctx.stroke();
  }
}

const FACING = { north: -Math.PI / 2, south: Math.PI / 2, east: 0, west: Math.PI };

function drawDog(ctx, x, y, cell, direction) {
  const cx = x + cell / 2;
  const cy = y + cell / 2;
  const r = cell * 0.32;
  ctx.save();
  ctx.translate(cx, cy);
  ctx.rotate(FACING[direction] ?? 0);
  // Body, ears and a nose that points where the dog faces.
  ctx.fillStyle = '#8a5a2b';
  ctx.beginPath();
  ctx.arc(0, 0, r, 0, 2 * Math.PI);
  ctx.fill();
  ctx.fillStyle = '#5b3a1a';
  ctx.beginPath();
  ctx.ellipse(-r * 0.2, -r * 0.85, r * 0.35, r * 0.2, -0.4, 0, 2 * Math.PI);
  ctx.ellipse(-r * 0.2, r * 0.85, r * 0.35, r * 0.2, 0.4, 0, 2 * Math.PI);
  ctx.fill();
  ctx.fillStyle = '#1f2328';
  ctx.beginPath();
  ctx.arc(r * 0.85, 0, r * 0.18, 0, 2 * Math.PI);
  ctx.fill();
  ctx.restore();
}
