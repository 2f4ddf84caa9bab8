// The chase task's sprite pairs (Loftin et al. 2014, Fig. 1b): the agent and
// the object it chases. Each sprite is drawn seen from above, facing +x,
// inside a circle of radius 1 around the origin; the caller translates,
// rotates and scales. Calm colours, dark outlines, so every sprite reads by
// its shape as well as its colour.

const OUTLINE = '#2b2f33';

function outline(ctx, width = 0.08) {
  ctx.strokeStyle = OUTLINE;
  ctx.lineWidth = width;
  ctx.lineJoin = 'round';
  ctx.lineCap = 'round';
}

function ellipse(ctx, x, y, rx, ry, fill) {
  ctx.beginPath();
  ctx.ellipse(x, y, rx, ry, 0, 0, 2 * Math.PI);
  ctx.fillStyle = fill;
  ctx.fill();
  ctx.stroke();
}

function eye(ctx, x, y, r = 0.09) {
  ctx.beginPath();
  ctx.arc(x, y, r, 0, 2 * Math.PI);
  ctx.fillStyle = OUTLINE;
  ctx.fill();
}

function dog(ctx) {
  outline(ctx);
  // Tail, body, head with two floppy ears, nose.
  ctx.beginPath();
  ctx.moveTo(-0.75, 0);
  ctx.quadraticCurveTo(-1.0, -0.1, -0.98, -0.35);
  ctx.stroke();
  ellipse(ctx, -0.15, 0, 0.62, 0.42, '#b9864f');
  ellipse(ctx, 0.5, 0, 0.36, 0.33, '#c99a63');
  ellipse(ctx, 0.38, -0.36, 0.18, 0.11, '#7a5230');
  ellipse(ctx, 0.38, 0.36, 0.18, 0.11, '#7a5230');
  eye(ctx, 0.86, 0, 0.1);
  eye(ctx, 0.6, -0.13, 0.055);
  eye(ctx, 0.6, 0.13, 0.055);
}

function rat(ctx) {
  outline(ctx, 0.07);
  ctx.beginPath();
  ctx.moveTo(-0.55, 0);
  ctx.bezierCurveTo(-0.8, 0.25, -0.9, -0.25, -1.0, 0.05);
  ctx.stroke();
  // A pear-shaped body tapering to the nose.
  ctx.beginPath();
  ctx.moveTo(0.9, 0);
  ctx.quadraticCurveTo(0.35, -0.42, -0.55, -0.3);
  ctx.quadraticCurveTo(-0.75, 0, -0.55, 0.3);
  ctx.quadraticCurveTo(0.35, 0.42, 0.9, 0);
  ctx.fillStyle = '#9a9a94';
  ctx.fill();
  ctx.stroke();
  ellipse(ctx, 0.25, -0.3, 0.14, 0.12, '#e2b7b0');
  ellipse(ctx, 0.25, 0.3, 0.14, 0.12, '#e2b7b0');
  eye(ctx, 0.5, -0.11, 0.05);
  eye(ctx, 0.5, 0.11, 0.05);
  eye(ctx, 0.9, 0, 0.06);
}

function robot(ctx) {
  outline(ctx);
  // Wheels on both sides, a square body, a sensor pointing forward.
  ctx.fillStyle = '#4a4f57';
  ctx.fillRect(-0.6, -0.85, 1.1, 0.22);
  ctx.fillRect(-0.6, 0.63, 1.1, 0.22);
  ctx.beginPath();
  ctx.roundRect(-0.7, -0.62, 1.3, 1.24, 0.18);
  ctx.fillStyle = '#9fb3c8';
  ctx.fill();
  ctx.stroke();
  ctx.beginPath();
  ctx.roundRect(0.35, -0.28, 0.45, 0.56, 0.1);
  ctx.fillStyle = '#5d7391';
  ctx.fill();
  ctx.stroke();
  ctx.beginPath();
  ctx.arc(0.62, 0, 0.1, 0, 2 * Math.PI);
  ctx.fillStyle = '#f6f5f1';
  ctx.fill();
}

function battery(ctx) {
  outline(ctx, 0.07);
  // Body lying along the heading, terminal cap at the front, a plus sign.
  ctx.beginPath();
  ctx.roundRect(-0.75, -0.42, 1.4, 0.84, 0.1);
  ctx.fillStyle = '#d8b65a';
  ctx.fill();
  ctx.stroke();
  ctx.beginPath();
  ctx.rect(0.65, -0.18, 0.2, 0.36);
  ctx.fillStyle = '#8a8f96';
  ctx.fill();
  ctx.stroke();
  ctx.beginPath();
  ctx.moveTo(0.05, -0.2);
  ctx.lineTo(0.05, 0.2);
  ctx.moveTo(-0.15, 0);
  ctx.lineTo(0.25, 0);
  ctx.stroke();
}

function snake(ctx) {
  outline(ctx, 0.06);
  // A wavy body ending in a head with a forked tongue.
  ctx.beginPath();
  ctx.moveTo(-1.0, 0.1);
  ctx.bezierCurveTo(-0.7, -0.55, -0.35, 0.55, 0.0, 0.0);
  ctx.bezierCurveTo(0.2, -0.3, 0.35, -0.1, 0.45, 0.0);
  ctx.lineWidth = 0.34;
  ctx.strokeStyle = OUTLINE;
  ctx.stroke();
  ctx.lineWidth = 0.22;
  ctx.strokeStyle = '#7ea46b';
  ctx.stroke();
  outline(ctx, 0.06);
  ellipse(ctx, 0.6, 0, 0.3, 0.24, '#7ea46b');
  ctx.beginPath();
  ctx.moveTo(0.88, 0);
  ctx.lineTo(1.0, 0);
  ctx.lineTo(1.08, -0.07);
  ctx.moveTo(1.0, 0);
  ctx.lineTo(1.08, 0.07);
  ctx.strokeStyle = '#9b1c1c';
  ctx.stroke();
  eye(ctx, 0.68, -0.11, 0.05);
  eye(ctx, 0.68, 0.11, 0.05);
}

function bird(ctx) {
  outline(ctx, 0.07);
  // Spread wings, a round body, a beak.
  ctx.beginPath();
  ctx.moveTo(0.1, -0.15);
  ctx.lineTo(-0.35, -0.95);
  ctx.lineTo(-0.45, -0.15);
  ctx.closePath();
  ctx.moveTo(0.1, 0.15);
  ctx.lineTo(-0.35, 0.95);
  ctx.lineTo(-0.45, 0.15);
  ctx.closePath();
  ctx.fillStyle = '#8fa9c7';
  ctx.fill();
  ctx.stroke();
  ellipse(ctx, -0.1, 0, 0.5, 0.3, '#b5c7dc');
  ellipse(ctx, 0.45, 0, 0.22, 0.2, '#b5c7dc');
  ctx.beginPath();
  ctx.moveTo(0.64, -0.08);
  ctx.lineTo(0.9, 0);
  ctx.lineTo(0.64, 0.08);
  ctx.closePath();
  ctx.fillStyle = '#d8a24a';
  ctx.fill();
  ctx.stroke();
  eye(ctx, 0.52, -0.08, 0.045);
  eye(ctx, 0.52, 0.08, 0.045);
}

function arrow(ctx) {
  outline(ctx);
  ctx.beginPath();
  ctx.moveTo(0.95, 0);
  ctx.lineTo(0.1, -0.7);
  ctx.lineTo(0.1, -0.28);
  ctx.lineTo(-0.85, -0.28);
  ctx.lineTo(-0.85, 0.28);
  ctx.lineTo(0.1, 0.28);
  ctx.lineTo(0.1, 0.7);
  ctx.closePath();
  ctx.fillStyle = '#5d7391';
  ctx.fill();
  ctx.stroke();
}

function square(ctx) {
  outline(ctx);
  ctx.beginPath();
  ctx.rect(-0.6, -0.6, 1.2, 1.2);
  ctx.fillStyle = '#c79a7a';
  ctx.fill();
  ctx.stroke();
}

export const SPRITES = {
  dog_rat: { agent: dog, object: rat },
  robot_battery: { agent: robot, object: battery },
  snake_bird: { agent: snake, object: bird },
  arrow_square: { agent: arrow, object: square },
};
