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
