// Draws single-box Sokoban (Raza et al.) on a canvas: walls, floor, the goal,
// the box and the robot. Wire format (the welcome's environment and each
// state):
//   environment {domain: 'sokoban', width, height, walls: [{x, y}], goal: {x, y}}
//   state       {agent: {x, y}, box: {x, y}}
// Coordinates are those of learner/sokoban/layout.hpp: x grows east, y grows
// south (row 0 is drawn at the top). Cells outside the map count as walls.
//
// Colour is never the only signal: walls carry a brick pattern, the goal a
// ring and flag, the box a cross-braced crate, the robot a face; a box on the
// goal gets a check mark.

const FLOOR = '#f3f1ea';
const FLOOR_LINE = '#dcd8cc';
const WALL = '#4a4f57';
const WALL_LINE = '#6b717a';
const GOAL = '#1d6b34';
const BOX = '#b07a3b';
const BOX_EDGE = '#5b3a1a';
const ROBOT = '#1f5fa8';
const ROBOT_DARK = '#12386a';
const INK = '#1f2328';

export class SokobanRenderer {
  constructor(canvas, environment = null) {
    this.canvas = canvas;
    this.context = canvas.getContext('2d');
    this.environment = null;
    this.wallSet = new Set();
    this.animation = null;
    if (environment) this.setEnvironment(environment);
  }

  // Takes the environment from the server's welcome (or a practice start).
  setEnvironment(environment) {
    this.environment = environment;
    this.wallSet = new Set((environment.walls ?? []).map((w) => `${w.x},${w.y}`));
  }

  isWall(x, y) {
    const { width, height } = this.environment;
    if (x < 0 || y < 0 || x >= width || y >= height) return true;
    return this.wallSet.has(`${x},${y}`);
  }

  // Sizes the backing store to the displayed size times devicePixelRatio so
  // edges stay crisp; returns the cell size in device pixels.
  #fit() {
    const ratio = window.devicePixelRatio || 1;
    const { width, height } = this.environment;
    const shown = this.canvas.clientWidth || this.canvas.width;
    const cell = Math.max(1, Math.floor((shown * ratio) / Math.max(width, height)));
    const w = cell * width;
    const h = cell * height;
    if (this.canvas.width !== w || this.canvas.height !== h) {
      this.canvas.width = w;
      this.canvas.height = h;
    }
    return cell;
  }

  draw(state) {
    this.#stopAnimation();
    this.#paint(state.agent, state.box, state);
  }

  // Slides robot (and box, if it moved) from `from` to `to` over `duration`
  // ms; resolves when the last frame is drawn. A new draw() or animate()
  // cancels a running one (its promise still resolves).
  animate(from, to, duration = 400) {
    this.#stopAnimation();
    const reduce = window.matchMedia?.('(prefers-reduced-motion: reduce)').matches;
    if (reduce || duration <= 0) {
      this.#paint(to.agent, to.box, to);
      return Promise.resolve();
    }
    return new Promise((resolve) => {
      const start = performance.now();
      const lerp = (a, b, t) => ({ x: a.x + (b.x - a.x) * t, y: a.y + (b.y - a.y) * t });
      const frame = (now) => {
        const t = Math.min(1, (now - start) / duration);
        const eased = t < 0.5 ? 2 * t * t : 1 - ((-2 * t + 2) ** 2) / 2;
        const last = t >= 1;
        this.#paint(lerp(from.agent, to.agent, eased), lerp(from.box, to.box, eased), last ? to : null);
        if (last) {
          this.animation = null;
          resolve();
        } else {
          this.animation = { id: requestAnimationFrame(frame), resolve };
        }
      };
      this.animation = { id: requestAnimationFrame(frame), resolve };
    });
  }

  #stopAnimation() {
    if (!this.animation) return;
    cancelAnimationFrame(this.animation.id);
    const { resolve } = this.animation;
    this.animation = null;
    resolve();
  }

  // `settled` is the state when agent and box sit on whole cells (no check
  // mark mid-slide).
  #paint(agent, box, settled) {
    const cell = this.#fit();
    const ctx = this.context;
    const { width, height, goal } = this.environment;
    ctx.clearRect(0, 0, this.canvas.width, this.canvas.height);
    for (let y = 0; y < height; y += 1) {
      for (let x = 0; x < width; x += 1) {
        if (this.isWall(x, y)) drawWall(ctx, x * cell, y * cell, cell);
        else drawFloor(ctx, x * cell, y * cell, cell);
      }
    }
    drawGoal(ctx, goal.x * cell, goal.y * cell, cell);
    const onGoal = settled && settled.box.x === goal.x && settled.box.y === goal.y;
    drawBox(ctx, box.x * cell, box.y * cell, cell, onGoal);
    drawRobot(ctx, agent.x * cell, agent.y * cell, cell);
  }
}

function drawFloor(ctx, x, y, cell) {
  ctx.fillStyle = FLOOR;
  ctx.fillRect(x, y, cell, cell);
  ctx.strokeStyle = FLOOR_LINE;
  ctx.lineWidth = Math.max(1, Math.round(cell * 0.02));
  ctx.strokeRect(x + 0.5, y + 0.5, cell - 1, cell - 1);
}

// Two courses of bricks, so walls read as walls without their colour.
function drawWall(ctx, x, y, cell) {
  ctx.fillStyle = WALL;
  ctx.fillRect(x, y, cell, cell);
  ctx.strokeStyle = WALL_LINE;
  ctx.lineWidth = Math.max(1, Math.round(cell * 0.03));
  ctx.beginPath();
  const half = Math.round(cell / 2);
  ctx.moveTo(x, y + half);
  ctx.lineTo(x + cell, y + half);
  ctx.moveTo(x + half, y);
  ctx.lineTo(x + half, y + half);
  ctx.moveTo(x + Math.round(cell / 4), y + half);
  ctx.lineTo(x + Math.round(cell / 4), y + cell);
  ctx.moveTo(x + Math.round((3 * cell) / 4), y + half);
  ctx.lineTo(x + Math.round((3 * cell) / 4), y + cell);
  ctx.stroke();
}

// A ring with a small flag: the target, recognisable by shape alone.
function drawGoal(ctx, x, y, cell) {
  const cx = x + cell / 2;
  const cy = y + cell / 2;
  ctx.strokeStyle = GOAL;
  ctx.lineWidth = Math.max(2, cell * 0.07);
  ctx.beginPath();
  ctx.arc(cx, cy, cell * 0.36, 0, 2 * Math.PI);
  ctx.stroke();
  ctx.beginPath();
  ctx.arc(cx, cy, cell * 0.2, 0, 2 * Math.PI);
  ctx.stroke();
  ctx.fillStyle = GOAL;
  ctx.beginPath();
  ctx.arc(cx, cy, cell * 0.06, 0, 2 * Math.PI);
  ctx.fill();
}

function drawBox(ctx, x, y, cell, onGoal) {
  const m = cell * 0.14;
  const s = cell - 2 * m;
  ctx.fillStyle = BOX;
  ctx.strokeStyle = BOX_EDGE;
  ctx.lineWidth = Math.max(2, cell * 0.06);
  ctx.beginPath();
  ctx.roundRect(x + m, y + m, s, s, cell * 0.05);
  ctx.fill();
  ctx.stroke();
  // Cross bracing of a crate.
  ctx.lineWidth = Math.max(1, cell * 0.04);
  ctx.beginPath();
  ctx.moveTo(x + m, y + m);
  ctx.lineTo(x + m + s, y + m + s);
  ctx.moveTo(x + m + s, y + m);
  ctx.lineTo(x + m, y + m + s);
  ctx.stroke();
  if (onGoal) {
    // A check mark on a light disc: "done" without relying on colour.
    ctx.fillStyle = '#ffffff';
    ctx.beginPath();
    ctx.arc(x + cell / 2, y + cell / 2, cell * 0.22, 0, 2 * Math.PI);
    ctx.fill();
    ctx.strokeStyle = GOAL;
    ctx.lineWidth = Math.max(2, cell * 0.07);
    ctx.beginPath();
    ctx.moveTo(x + cell * 0.38, y + cell * 0.5);
    ctx.lineTo(x + cell * 0.47, y + cell * 0.6);
    ctx.lineTo(x + cell * 0.63, y + cell * 0.4);
    ctx.stroke();
  }
}

// A rounded robot head with eyes, a mouth and an antenna.
function drawRobot(ctx, x, y, cell) {
  const m = cell * 0.2;
  const s = cell - 2 * m;
  ctx.fillStyle = ROBOT;
  ctx.strokeStyle = ROBOT_DARK;
  ctx.lineWidth = Math.max(1, cell * 0.04);
  ctx.beginPath();
  ctx.roundRect(x + m, y + m + cell * 0.06, s, s - cell * 0.06, cell * 0.12);
  ctx.fill();
  ctx.stroke();
  ctx.beginPath();
  ctx.moveTo(x + cell / 2, y + m + cell * 0.06);
  ctx.lineTo(x + cell / 2, y + m - cell * 0.06);
  ctx.stroke();
  ctx.fillStyle = ROBOT_DARK;
  ctx.beginPath();
  ctx.arc(x + cell / 2, y + m - cell * 0.08, cell * 0.05, 0, 2 * Math.PI);
  ctx.fill();
  ctx.fillStyle = '#ffffff';
  const eyeY = y + cell * 0.45;
  for (const ex of [x + cell * 0.38, x + cell * 0.62]) {
    ctx.beginPath();
    ctx.arc(ex, eyeY, cell * 0.07, 0, 2 * Math.PI);
    ctx.fill();
  }
  ctx.fillStyle = INK;
  for (const ex of [x + cell * 0.38, x + cell * 0.62]) {
    ctx.beginPath();
    ctx.arc(ex, eyeY, cell * 0.035, 0, 2 * Math.PI);
    ctx.fill();
  }
  ctx.fillStyle = '#ffffff';
  ctx.fillRect(x + cell * 0.38, y + cell * 0.62, cell * 0.24, cell * 0.05);
}
