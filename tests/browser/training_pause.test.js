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
import { enrol, stepOnScreen } from './trainer_helpers.js';

const study = join(process.env.CLICKER_SOURCE_DIR, 'tests/browser/studies/training-cleanup');
const HIDDEN_MS = 2500; // five 0.5 s steps would have passed


function setVisibility(page, state) {
  return page.evaluate((s) => {
    Object.defineProperty(document, 'visibilityState', { configurable: true, get: () => s });
    Object.defineProperty(document, 'hidden', { configurable: true, get: () => s === 'hidden' });
    document.dispatchEvent(new Event('visibilitychange'));
  }, state);
}

test('a hidden tab pauses the block until "Click to continue", and the pause is stored with its duration', async () => {
  const dir = freshDir('training-pause');
  const server = await startServer(dir, ['--study', study]);
  const browser = await launchBrowser();
  try {
    const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
    const page = await context.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await enrol(page, server.url);
    await page.goto(`${server.url}/`);
    await page.waitForFunction(() => Number(document.querySelector('#world').dataset.step ?? -1) >= 1, null,
                               { timeout: 20000 });
    assert.equal(await page.locator('#pause-overlay').isVisible(), false);

    await setVisibility(page, 'hidden');
    const hiddenAt = Date.now();
    await page.waitForTimeout(300); // a step already on its way may still land
    const stepWhenHidden = await stepOnScreen(page);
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
    await page.getByRole('button', { name: 'Click to continue' }).click();
    const pausedFor = Date.now() - hiddenAt;
    assert.equal(await page.locator('#pause-overlay').isVisible(), false);
    await page.waitForFunction((s) => Number(document.querySelector('#world').dataset.step) > s, stepWhenHidden,
                               { timeout: 10000 });
    assert.equal(await page.evaluate(() => document.activeElement?.id), 'trainer');

    // The window losing focus pauses too (reason "blur").
    const stepBeforeBlur = await stepOnScreen(page);
    await page.evaluate(() => window.dispatchEvent(new Event('blur')));
    assert.equal(await page.locator('#pause-overlay').isVisible(), true);
    await page.waitForTimeout(1000);
    await page.getByRole('button', { name: 'Click to continue' }).click();
    await page.waitForFunction((s) => Number(document.querySelector('#world').dataset.step) > s, stepBeforeBlur + 1,
                               { timeout: 10000 });

    await page.keyboard.press('f');
    await page.waitForFunction(() => document.body.dataset.blockEnded === 'true', null, { timeout: 10000 });
    assert.deepEqual(errors, []);

    const pauses = exportTable(server.db, dir, 'tables/training_pauses');
    assert.deepEqual(pauses.map((p) => p.reason).sort(), ['blur', 'hidden'], JSON.stringify(pauses));
    const blur = pauses.find((p) => p.reason === 'blur');
    assert.ok(Number(blur.duration_us) >= 1000000, `blur pause of ${blur.duration_us} us`);
    const pause = pauses.find((p) => p.reason === 'hidden');
    const duration = Number(pause.duration_us) / 1000;
    // The server's duration spans the page's pause and resume messages: at
    // least the time the test kept the tab hidden and waited, at most the
    // whole span measured here plus message latency.
    assert.ok(duration >= HIDDEN_MS + 1200, `pause of ${duration} ms`);
    assert.ok(duration <= pausedFor + 500, `pause of ${duration} ms, test measured ${pausedFor} ms`);
    // (the server rounds start, end and durations to whole microseconds separately)
    assert.ok(Math.abs(Number(pause.ended_us) - Number(pause.started_us) - Number(pause.duration_us)) <= 10);
    // The window that was open keeps its pause time, and the row names it.
    const steps = exportTable(server.db, dir, 'tables/training_steps');
    const open = steps.find((s) => s.step_index === pause.step_index);
    assert.ok(open, `the paused step ${pause.step_index} has a row`);
    assert.ok(Math.abs(Number(open.paused_us) - Number(pause.duration_us)) <= 10,
              `window paused ${open.paused_us} us, pause ${pause.duration_us} us`);
    assert.ok(Number(pause.step_index) >= stepWhenHidden - 1 && Number(pause.step_index) <= stepWhenHidden,
              `paused step ${pause.step_index}, on screen ${stepWhenHidden}`);
  } finally {
    await browser.close();
    await server.stop();
  }
});
