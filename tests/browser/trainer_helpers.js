// What the trainer-page tests share: enrolling through the participant API
// (consent accepted, so the page opens on the training phase) and waiting
// on the step drawn (#world's data-step) and the presses acknowledged.
import assert from 'node:assert/strict';

export async function enrol(page, url) {
  const start = await page.request.post(`${url}/api/participants`, { data: { query: '' } });
  assert.equal(start.status(), 200, await start.text());
  const consent = await page.request.post(`${url}/api/phases/0`, { data: { agree: true } });
  assert.equal(consent.status(), 200, await consent.text());
  assert.equal((await consent.json()).view.phase.type, 'training');
}

export const stepOnScreen = (page) => page.evaluate(() => Number(document.querySelector('#world')?.dataset.step ?? -1));

export const waitForStepAfter = (page, step) => page.waitForFunction(
  (s) => Number(document.querySelector('#world')?.dataset.step ?? -1) > s, step, { timeout: 20000 });

export const waitForAcks = (page, n) => page.waitForFunction(
  (k) => document.body.dataset.acknowledged === String(k), n, { timeout: 10000 });

// Records in the page, at every click and keydown, the step drawn then
// (#world's data-step) with performance.now(). The app stamps a press with
// performance.now() in its handler of the same event (client_time_ms), so a
// stored press can be matched with the step that was on screen when it was
// made, however long the test took between reading the step and pressing.
// Call before the page loads.
export function recordPressSteps(page) {
  return page.addInitScript(() => {
    window.pressSteps = [];
    const record = () => window.pressSteps.push({
      t: performance.now(), step: Number(document.querySelector('#world')?.dataset.step ?? -1),
    });
    document.addEventListener('click', record, true);
    document.addEventListener('keydown', record, true);
  });
}

// The step on screen at the event nearest a stored press's client_time_ms,
// from the page's record (or from `events`, read before the page closed).
export async function stepAtPress(page, row, events = null) {
  const recorded = events ?? await page.evaluate(() => window.pressSteps);
  const t = Number(row.client_time_ms);
  assert.ok(recorded.length > 0, 'the page recorded its clicks and keys');
  const nearest = recorded.reduce((a, b) => (Math.abs(b.t - t) < Math.abs(a.t - t) ? b : a));
  assert.ok(Math.abs(nearest.t - t) < 50, `no click or key near the press at ${t} ms: ${JSON.stringify(row)}`);
  return nearest.step;
}

// Every step has its render row (the frame that drew it), except perhaps the
// last few: a step drawn after the page received `ended` sends no render,
// and under load the last steps can arrive together with `ended`.
export function assertRendered(steps, renders, tail = 2) {
  const rendered = new Set(renders.map((r) => Number(r.step_index)));
  const indexes = new Set(steps.map((s) => Number(s.step_index)));
  for (const r of rendered) assert.ok(indexes.has(r), `a render row for step ${r}, which has no step row`);
  for (let i = 0; i < steps.length - tail; i += 1) assert.ok(rendered.has(i), `step ${i} has no render row`);
  for (const r of renders) assert.ok(Number(r.drawn_ms) >= Number(r.frame_time_ms), JSON.stringify(r));
}

// Cleanup world: the number of moves from each open cell to the inside of
// the room of `colour` (room borders are walls except at doors).
export function roomDistances(env, colour) {
  const inside = (r, x, y) => x >= r.left && x <= r.right && y >= r.bottom && y <= r.top;
  const border = (r, x, y) => inside(r, x, y) && (x === r.left || x === r.right || y === r.bottom || y === r.top);
  const open = (x, y) => x >= 0 && y >= 0 && x < env.width && y < env.height
    && (!env.rooms.some((r) => border(r, x, y)) || env.doors.some((d) => inside(d, x, y)));
  const room = env.rooms.find((r) => r.color === colour);
  assert.ok(room, `a ${colour} room`);
  const dist = new Map();
  const queue = [];
  for (let x = room.left + 1; x < room.right; x += 1) {
    for (let y = room.bottom + 1; y < room.top; y += 1) { dist.set(`${x},${y}`, 0); queue.push([x, y]); }
  }
  while (queue.length) {
    const [x, y] = queue.shift();
    for (const [dx, dy] of [[1, 0], [-1, 0], [0, 1], [0, -1]]) {
      const k = `${x + dx},${y + dy}`;
      if (!dist.has(k) && open(x + dx, y + dy)) { dist.set(k, dist.get(`${x},${y}`) + 1); queue.push([x + dx, y + dy]); }
    }
  }
  return (agent) => dist.get(`${agent.x},${agent.y}`) ?? Infinity;
}
