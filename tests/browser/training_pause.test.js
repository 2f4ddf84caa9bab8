// A hidden tab pauses the block (issue 7, "Timing you can trust"): with
// document.visibilityState overridden to "hidden" and a visibilitychange
// event, no step advances, the overlay shows "Click to continue" with the
// focus on it, presses do not count; after the tab is visible again only the
// click resumes the agent, and the pause row is stored with its duration.
// The window losing focus (blur) pauses the same way.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { freshDir, startServer, launchBrowser, exportTable } from './harness.js';
import { enrol, stepOnScreen, waitForStepAfter } from './trainer_helpers.js';

const study = join(process.env.CLICKER_SOURCE_DIR, 'tests/browser/studies/training-cleanup');
const HIDDEN_MS = 2500; // five 0.5 s steps would have passed


function setVisibility(page, state) {
  return page.evaluate((s) => {
    Object.defineProperty(document, 'visibilityState', { configurable: true, get: () => s });
    Object.defineProperty(document, 'hidden', { configurable: true, get: () => s === 'hidden' });
    document.dispatchEvent(new Event('visibilitychange'));
  }, state);
}

// What the server sent, each message with the time this test saw it. The
// server stamps a pause's start before it sends "paused" and its end after
// it receives "resume", so these times bracket the stored durations.
function recordServerMessages(page) {
  const seen = [];
  page.on('websocket', (ws) => ws.on('framereceived', (f) => {
    try {
      seen.push({ at: Date.now(), m: JSON.parse(f.payload) });
    } catch { /* not a protocol message */ }
  }));
  return seen;
}

async function waitForMessage(seen, type, after, timeoutMs = 10000) {
  const deadline = Date.now() + timeoutMs;
  for (;;) {
    const i = seen.findIndex((e, k) => k >= after && e.m.type === type);
    if (i >= 0) return i;
    assert.ok(Date.now() < deadline, `no "${type}" from the server within ${timeoutMs} ms`);
    await new Promise((r) => setTimeout(r, 10));
  }
}

// The last step the server sent before message i: nothing later comes
// while the block is paused (one connection keeps the order).
const lastStepBefore = (seen, i) => Math.max(...seen.slice(0, i).filter((e) => e.m.type === 'step').map((e) => e.m.index));

test('a hidden tab pauses the block until "Click to continue", and the pause is stored with its duration', async () => {
  const dir = freshDir('training-pause');
  const server = await startServer(dir, ['--study', study]);
  const browser = await launchBrowser();
  try {
    const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
    const page = await context.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    const seen = recordServerMessages(page);
    await enrol(page, server.url);
    await page.goto(`${server.url}/`);
    await waitForStepAfter(page, 0);
    assert.equal(await page.locator('#pause-overlay').isVisible(), false);

    const beforeHide = Date.now();
    await setVisibility(page, 'hidden');
    const hiddenPaused = await waitForMessage(seen, 'paused', 0);
    // A step already on its way when the page paused is still drawn.
    const stepWhenHidden = lastStepBefore(seen, hiddenPaused);
    await page.waitForFunction((s) => Number(document.querySelector('#world')?.dataset.step) === s, stepWhenHidden);
    assert.equal(await page.locator('#pause-overlay').isVisible(), true);
    assert.equal(await page.locator('#continue').textContent(), 'Click to continue');
    assert.equal(await page.evaluate(() => document.activeElement?.id), 'continue');
    assert.equal(await page.locator('#reward').isDisabled(), true);
    await page.waitForTimeout(HIDDEN_MS);
    assert.equal(await stepOnScreen(page), stepWhenHidden, 'no step advances while the tab is hidden');

    // Visible again: still paused until the participant clicks.
    await setVisibility(page, 'visible');
    await page.waitForTimeout(1200);
    assert.equal(await stepOnScreen(page), stepWhenHidden, 'becoming visible alone does not resume');
    assert.equal(await page.locator('#pause-overlay').isVisible(), true);
    const hiddenClick = Date.now();
    await page.getByRole('button', { name: 'Click to continue' }).click();
    const hiddenResumed = await waitForMessage(seen, 'resumed', hiddenPaused);
    assert.equal(await page.locator('#pause-overlay').isVisible(), false);
    await waitForStepAfter(page, stepWhenHidden);
    assert.equal(await page.evaluate(() => document.activeElement?.id), 'trainer');

    // The window losing focus pauses too (reason "blur").
    await page.evaluate(() => window.dispatchEvent(new Event('blur')));
    const blurPaused = await waitForMessage(seen, 'paused', hiddenResumed);
    assert.equal(await page.locator('#pause-overlay').isVisible(), true);
    await page.waitForTimeout(1000);
    const blurClick = Date.now();
    await page.getByRole('button', { name: 'Click to continue' }).click();
    await waitForMessage(seen, 'resumed', blurPaused);
    await waitForStepAfter(page, lastStepBefore(seen, blurPaused));

    await page.keyboard.press('f');
    await page.getByRole('dialog', { name: 'Finish training?' }).waitFor(); // Finish asks first; Enter confirms
    await page.keyboard.press('Enter');
    await page.waitForFunction(() => document.body.dataset.blockEnded === 'true', null, { timeout: 10000 });
    assert.deepEqual(errors, []);

    const pauses = exportTable(server.db, dir, 'tables/training_pauses');
    // (and the Finish dialog's own pause, while the participant confirmed)
    assert.deepEqual(pauses.map((p) => p.reason).sort(), ['blur', 'confirm', 'hidden'], JSON.stringify(pauses));
    // Each stored duration lies between the test's own marks around it (ms,
    // with a little room for the test's clock against the server's).
    const slack = 5;
    const blur = pauses.find((p) => p.reason === 'blur');
    const blurMs = Number(blur.duration_us) / 1000;
    assert.ok(blurMs >= blurClick - seen[blurPaused].at - slack, `blur pause of ${blurMs} ms`);
    const pause = pauses.find((p) => p.reason === 'hidden');
    const duration = Number(pause.duration_us) / 1000;
    assert.ok(duration >= hiddenClick - seen[hiddenPaused].at - slack, `pause of ${duration} ms`);
    assert.ok(duration >= HIDDEN_MS + 1200, `pause of ${duration} ms`);
    assert.ok(duration <= seen[hiddenResumed].at - beforeHide + slack,
              `pause of ${duration} ms, the test saw ${seen[hiddenResumed].at - beforeHide} ms`);
    // Start, end and duration come from the same two clock readings.
    assert.equal(Number(pause.ended_us) - Number(pause.started_us), Number(pause.duration_us));
    // The window that was open keeps its pause time, and the row names it.
    const steps = exportTable(server.db, dir, 'tables/training_steps');
    const open = steps.find((s) => s.step_index === pause.step_index);
    assert.ok(open, `the paused step ${pause.step_index} has a row`);
    // (the same span, each rounded down to whole microseconds on its own)
    assert.ok(Math.abs(Number(open.paused_us) - Number(pause.duration_us)) <= 1,
              `window paused ${open.paused_us} us, pause ${pause.duration_us} us`);
    assert.equal(Number(pause.step_index), stepWhenHidden, 'the pause names the step open when it began');
  } finally {
    await browser.close();
    await server.stop();
  }
});
