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
