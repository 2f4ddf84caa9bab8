// Draws the Cleanup world on a canvas: rooms in their colours, walls, doors,
// blocks (chairs and bags, drawn as the objects they are, outlined so they
// read on every room colour) and the dog (the chase task's dog, seen from
// above). Coordinates: x grows east, y grows north, so row y is drawn at
// (height - 1 - y). The state's direction is not kept by the world (it is
// always "south"), so the dog faces the way it last moved.
import { SPRITES } from './chase_sprites.js';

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
    this.facing = null; // the last move's direction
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
    if (FACING[step.action] !== undefined) this.facing = step.action;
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
    drawDog(ctx, px(state.agent.x), py(state.agent.y), cell, this.facing ?? state.agent.direction);
  }
}

const OUTLINE = '#1f2328';

// A chair seen from the side (backrest, seat, legs): the shape everyone
// reads as a chair, in the block's colour with a dark outline.
function drawChair(ctx, x, y, cell, colour) {
  const u = cell / 10;
  ctx.fillStyle = colour;
  ctx.strokeStyle = OUTLINE;
  ctx.lineWidth = Math.max(1, cell * 0.05);
  ctx.lineJoin = 'round';
  ctx.beginPath();
  ctx.roundRect(x + 2.2 * u, y + 1.2 * u, 1.6 * u, 5.2 * u, 0.6 * u); // backrest
  ctx.fill();
  ctx.stroke();
  ctx.beginPath();
  ctx.roundRect(x + 2.2 * u, y + 5.2 * u, 6 * u, 1.4 * u, 0.4 * u); // seat
  ctx.fill();
  ctx.stroke();
  ctx.beginPath(); // legs
  ctx.moveTo(x + 2.9 * u, y + 6.6 * u);
  ctx.lineTo(x + 2.9 * u, y + 9 * u);
  ctx.moveTo(x + 7.5 * u, y + 6.6 * u);
  ctx.lineTo(x + 7.5 * u, y + 9 * u);
  ctx.lineWidth = Math.max(1.5, cell * 0.09);
  ctx.stroke();
}

// A bag: a body wider at the bottom, a handle and a clasp.
function drawBag(ctx, x, y, cell, colour) {
  const u = cell / 10;
  ctx.strokeStyle = OUTLINE;
  ctx.lineWidth = Math.max(1.5, cell * 0.08);
  ctx.beginPath(); // handle
  ctx.arc(x + 5 * u, y + 4.2 * u, 2 * u, Math.PI, 0);
  ctx.stroke();
  ctx.fillStyle = colour;
  ctx.lineWidth = Math.max(1, cell * 0.05);
  ctx.beginPath();
  ctx.moveTo(x + 2.6 * u, y + 4 * u);
  ctx.lineTo(x + 7.4 * u, y + 4 * u);
  ctx.lineTo(x + 8.6 * u, y + 8.8 * u);
  ctx.lineTo(x + 1.4 * u, y + 8.8 * u);
  ctx.closePath();
  ctx.fill();
  ctx.stroke();
  ctx.fillStyle = '#f6f5f1';
  ctx.fillRect(x + 4.4 * u, y + 5 * u, 1.2 * u, 0.9 * u); // clasp
  ctx.strokeRect(x + 4.4 * u, y + 5 * u, 1.2 * u, 0.9 * u);
}

function drawBlock(ctx, block, x, y, cell) {
  const colour = BLOCK_COLOURS[block.color] ?? '#555555';
  if (block.shape === 'chair') drawChair(ctx, x, y, cell, colour);
  else drawBag(ctx, x, y, cell, colour);
}

const FACING = { north: -Math.PI / 2, south: Math.PI / 2, east: 0, west: Math.PI };

// The chase task's dog (seen from above, facing +x), turned the way it faces.
function drawDog(ctx, x, y, cell, direction) {
  ctx.save();
  ctx.translate(x + cell / 2, y + cell / 2);
  ctx.rotate(FACING[direction] ?? FACING.south);
  ctx.scale(cell * 0.42, cell * 0.42);
  SPRITES.dog_rat.agent(ctx);
  ctx.restore();
}
