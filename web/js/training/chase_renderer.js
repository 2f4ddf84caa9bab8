// Draws Loftin et al.'s chase task on a canvas: the agent in the middle of a
// field, an object arriving at one of 12 points (3 per edge). Each step is
// animated within a fraction of the time since the previous step: the agent
// turns and runs toward the edge it chose and back; the object it met either
// flees back out over its edge (chased away) or walks in and fades out
// (entered); then the next arrival slides in from outside its edge.
//
// Wire format (docs/PROTOCOL.md):
//   environment {domain: 'chase', sprites: 'dog_rat'|'robot_battery'|'snake_bird'|'arrow_square',
//                edges: ['north', 'south', 'east', 'west'], points_per_edge: 3}
//   state       {arrival: {edge, point}}
//   step        {index, action (an edge), observed: {edge, point}, outcome: 'chased_away'|'entered', state}
// Points count from the west end of the north and south edges and from the
// north end of the east and west edges.
//
// With prefers-reduced-motion the step is shown as two still pictures
// instead of a movement: the agent at the edge it ran to with the object's
// outcome, then, after the same time, the resting field with the next
// arrival.
import { SPRITES } from './chase_sprites.js';

const FIELD = '#e3ebdc';
const FIELD_EDGE = '#7d8a72';
const MARK = '#b9c6ad';
const EDGE_ORDER = ['north', 'south', 'east', 'west']; // learner/chase numbering

// Where things sit, in field units (0..1, y grows downward on screen).
const REST_INSET = 0.1;  // an arrived object waits this far inside its edge
const OUTSIDE = -0.09;   // and comes from (or flees to) this far outside it
const RUN = 0.24;        // how far the agent runs toward an edge
const SPRITE = 0.11;     // sprite radius

// Animation length: most of the time since the previous step, within bounds,
// so a fast agent's outcome is still seen and a slow one does not drag.
const FIRST_ANIMATION_MS = 500;
const MIN_ANIMATION_MS = 120;
const MAX_ANIMATION_MS = 600;
const ANIMATION_SHARE = 0.8;

const HEADING = { north: -Math.PI / 2, south: Math.PI / 2, east: 0, west: Math.PI };
const NORMAL = { north: [0, -1], south: [0, 1], east: [1, 0], west: [-1, 0] };

function edgeName(edge) {
  return typeof edge === 'number' ? EDGE_ORDER[edge] : edge;
}

// The point on the field where an arrival waits (depth 0 = on the edge,
// negative = outside it).
function position(arrival, pointsPerEdge, depth = REST_INSET) {
  const edge = edgeName(arrival.edge);
  const along = (arrival.point + 1) / (pointsPerEdge + 1);
  switch (edge) {
    case 'north': return [along, depth];
    case 'south': return [along, 1 - depth];
    case 'east': return [1 - depth, along];
    default: return [depth, along];
  }
}

const reducedMotion = () => window.matchMedia?.('(prefers-reduced-motion: reduce)').matches ?? false;
const clamp01 = (u) => Math.min(1, Math.max(0, u));
const ease = (u) => (u < 0.5 ? 2 * u * u : 1 - ((-2 * u + 2) ** 2) / 2);
const lerp = (a, b, u) => [a[0] + (b[0] - a[0]) * u, a[1] + (b[1] - a[1]) * u];

export class ChaseRenderer {
  #animation = null; // {start, duration, step}
  #frame = 0;
  #still = 0; // the timer of the second still picture (reduced motion)
  #lastStepTime = null;
  #state = null;
  #facing = 'north';

  constructor(canvas, environment) {
    this.canvas = canvas;
    this.context = canvas.getContext('2d');
    this.pointsPerEdge = environment.points_per_edge ?? 3;
    this.sprites = SPRITES[environment.sprites] ?? SPRITES.dog_rat;
  }

  // The resting picture: the agent in the middle, the current arrival waiting.
  drawState(state) {
    this.#stop();
    this.#state = state;
    this.#paint(null, 1);
  }

  // Called inside a requestAnimationFrame callback: paints the step's first
  // frame now (the agent already turned and started to run, so the frame
  // that is acknowledged as "drawn" shows the step) and animates the rest.
  drawStep(step, frameTime) {
    this.#stop();
    const since = this.#lastStepTime === null ? null : frameTime - this.#lastStepTime;
    this.#lastStepTime = frameTime;
    const duration = since === null
      ? FIRST_ANIMATION_MS
      : Math.min(MAX_ANIMATION_MS, Math.max(MIN_ANIMATION_MS, since * ANIMATION_SHARE));
    this.#facing = edgeName(step.action) ?? this.#facing;
    this.#state = step.state;
    if (reducedMotion()) {
      this.#paint(step, 0.45);
      this.#still = setTimeout(() => this.#paint(step, 1), duration);
      return;
    }
    this.#animation = { start: frameTime, duration, step };
    this.#paint(step, 0);
    this.#frame = requestAnimationFrame((now) => this.#tick(now));
  }

  #tick(now) {
    const a = this.#animation;
    if (!a) return;
    const u = clamp01((now - a.start) / a.duration);
    this.#paint(a.step, u);
    if (u < 1) this.#frame = requestAnimationFrame((t) => this.#tick(t));
    else this.#animation = null;
  }

  #stop() {
    cancelAnimationFrame(this.#frame);
    clearTimeout(this.#still);
    this.#animation = null;
  }

  // Backing store = displayed size x devicePixelRatio, so edges stay crisp.
  #fit() {
    const ratio = window.devicePixelRatio || 1;
    const side = Math.round(this.canvas.clientWidth * ratio) || this.canvas.width;
    if (this.canvas.width !== side || this.canvas.height !== side) {
      this.canvas.width = side;
      this.canvas.height = side;
    }
    return side;
  }

  // u: progress of the step's animation (1 = at rest).
  #paint(step, u) {
    const side = this.#fit();
    const ctx = this.context;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, side, side);
    ctx.save();
    ctx.scale(side, side); // field units from here on
    this.#paintField(ctx, side);

    // The agent: out toward its chosen edge and back. The run starts a
    // third of the way out, so the step's first frame already differs.
    const [nx, ny] = NORMAL[this.#facing] ?? [0, -1];
    const reach = step ? RUN * Math.sin(Math.PI * (0.12 + 0.88 * u)) : 0;
    const agent = [0.5 + nx * reach, 0.5 + ny * reach];

    if (step && u < 1) this.#paintOutcome(ctx, step, u);
    const arrival = this.#state?.arrival;
    if (arrival) {
      // The next arrival slides in during the second half of the animation.
      const v = step ? clamp01((u - 0.5) / 0.5) : 1;
      if (v > 0) {
        const from = position(arrival, this.pointsPerEdge, OUTSIDE);
        const to = position(arrival, this.pointsPerEdge);
        const inward = HEADING[edgeName(arrival.edge)] + Math.PI;
        this.#sprite(ctx, this.sprites.object, lerp(from, to, ease(v)), inward, v);
      }
    }
    this.#sprite(ctx, this.sprites.agent, agent, HEADING[this.#facing] ?? -Math.PI / 2, 1);
    ctx.restore();
  }

  #paintOutcome(ctx, step, u) {
    const rest = position(step.observed, this.pointsPerEdge);
    const edge = edgeName(step.observed.edge);
    if (step.outcome === 'chased_away') {
      // Flees outward over its edge, facing away from the agent.
      const w = ease(clamp01(u / 0.6));
      const to = position(step.observed, this.pointsPerEdge, OUTSIDE * 1.5);
      this.#sprite(ctx, this.sprites.object, lerp(rest, to, w), HEADING[edge], 1 - clamp01((u - 0.35) / 0.3));
    } else {
      // Walks into the field toward the middle and fades out, shrinking.
      const w = ease(clamp01(u / 0.7));
      const to = lerp(rest, [0.5, 0.5], 0.45);
      const alpha = 1 - clamp01((u - 0.25) / 0.45);
      this.#sprite(ctx, this.sprites.object, lerp(rest, to, w), HEADING[edge] + Math.PI, alpha, 1 - 0.5 * w);
    }
  }

  #paintField(ctx, side) {
    const m = 0.02;
    ctx.fillStyle = FIELD;
    ctx.fillRect(m, m, 1 - 2 * m, 1 - 2 * m);
    ctx.strokeStyle = FIELD_EDGE;
    ctx.lineWidth = 3 / side;
    ctx.strokeRect(m, m, 1 - 2 * m, 1 - 2 * m);
    // Small ticks mark the 12 places an object can arrive.
    ctx.strokeStyle = MARK;
    ctx.lineWidth = 4 / side;
    ctx.beginPath();
    for (const edge of EDGE_ORDER) {
      for (let point = 0; point < this.pointsPerEdge; point += 1) {
        const [x, y] = position({ edge, point }, this.pointsPerEdge, m);
        const [nx, ny] = NORMAL[edge];
        ctx.moveTo(x, y);
        ctx.lineTo(x - nx * 0.025, y - ny * 0.025);
      }
    }
    ctx.stroke();
  }

  #sprite(ctx, draw, [x, y], heading, alpha, scale = 1) {
    if (alpha <= 0) return;
    ctx.save();
    ctx.globalAlpha = alpha;
    ctx.translate(x, y);
    ctx.rotate(heading);
    ctx.scale(SPRITE * scale, SPRITE * scale);
    draw(ctx);
    ctx.restore();
  }
}
