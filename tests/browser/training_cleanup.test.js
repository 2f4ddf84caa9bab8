// The trainer's page in a Cleanup-world block (tests/browser/studies/
// training-cleanup: 0.5 s fixed steps, keys P/N/F, finish allowed): a
// Reward click, a Punish key, a held Reward key that counts once, a key
// pressed while the training area does not have focus that does not count,
// each press confirmed with an icon and a word, and the Finish key that
// ends the block. The rows are read back through `clicker export`.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { freshDir, startServer, launchBrowser, exportTable } from './harness.js';
import { assertRendered, enrol, recordPressSteps, stepAtPress, stepOnScreen, waitForAcks, waitForStepAfter } from './trainer_helpers.js';

const study = join(process.env.CLICKER_SOURCE_DIR, 'tests/browser/studies/training-cleanup');


test('Cleanup block: clicks and keys are stored with their steps, held keys count once, Finish ends it', async () => {
  const dir = freshDir('training-cleanup');
  const server = await startServer(dir, ['--study', study]);
  const browser = await launchBrowser();
  try {
    const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
    const page = await context.newPage();
    await recordPressSteps(page);
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await enrol(page, server.url);
    await page.goto(`${server.url}/`);
    // The study shell builds the trainer once it has the participant's phase.
    await page.waitForSelector('#confirm', { state: 'attached' });
    // Every confirmation the page shows, in order (each lasts ~300 ms).
    await page.evaluate(() => {
      window.confirmations = [];
      const line = document.querySelector('#confirm');
      new MutationObserver(() => {
        if (line.textContent) window.confirmations.push(line.textContent);
      }).observe(line, { childList: true, characterData: true, subtree: true });
      // The connection line's texts: the shell replaces the trainer as soon
      // as the block has ended, so its last words are recorded as they appear.
      window.statuses = [];
      const status = document.querySelector('#connection');
      new MutationObserver(() => window.statuses.push(status.textContent))
        .observe(status, { childList: true, characterData: true, subtree: true });
    });
    await waitForStepAfter(page, 0);

    // The legend names every key; the step count is not shown (no max_steps
    // label needed: this block has one, 400).
    const legend = await page.locator('#legend').textContent();
    for (const word of ['P', 'Reward', 'N', 'Punish', 'F', 'Finish training']) assert.ok(legend.includes(word), legend);
    assert.match(await page.locator('#training-steps').textContent(), /^Step \d+ of 400$/);

    const clickStep = await stepOnScreen(page);
    await page.getByRole('button', { name: 'Reward' }).click();
    await waitForAcks(page, 1);

    await waitForStepAfter(page, clickStep);
    const keyStep = await stepOnScreen(page);
    await page.keyboard.press('n');
    await waitForAcks(page, 2);

    // A held key: one keydown, then auto-repeats (event.repeat), one release.
    await waitForStepAfter(page, keyStep);
    const heldStep = await stepOnScreen(page);
    await page.keyboard.down('p');
    await page.keyboard.down('p');
    await page.keyboard.down('p');
    await page.keyboard.up('p');
    await waitForAcks(page, 3);

    // Focus outside the training area: keys do not count.
    await page.evaluate(() => document.activeElement.blur());
    await page.keyboard.press('p');
    await page.keyboard.press('n');
    await page.waitForTimeout(1200);
    assert.equal(await page.evaluate(() => document.body.dataset.acknowledged), '3');

    // Back in the area, F finishes the block.
    await page.locator('#trainer').focus();
    await page.keyboard.press('f');
    await page.waitForFunction(() => document.body.dataset.blockEnded === 'true', null, { timeout: 10000 });
    await page.waitForFunction(() => window.statuses.some((t) => /This block is over/.test(t)), null, { timeout: 10000 });

    const confirmations = await page.evaluate(() => window.confirmations);
    assert.deepEqual(confirmations, ['\u2714 Reward sent', '\u2716 Punish sent', '\u2714 Reward sent', '\u25A0 Finishing…']);
    assert.deepEqual(errors, []);

    const rows = exportTable(server.db, dir, 'tables/training_feedback')
      .sort((a, b) => Number(a.client_seq) - Number(b.client_seq));
    assert.equal(rows.length, 3, JSON.stringify(rows));
    assert.deepEqual(rows.map((r) => [r.value, r.input]), [['1', 'button'], ['-1', 'key'], ['1', 'key']]);
    // A press names the step on screen at the press (at least the one the
    // test read before pressing).
    for (const [i, read] of [clickStep, keyStep, heldStep].entries()) {
      const shown = Number(rows[i].shown_step);
      assert.equal(shown, await stepAtPress(page, rows[i]), JSON.stringify(rows[i]));
      assert.ok(shown >= read, JSON.stringify(rows[i]));
    }

    const sessions = exportTable(server.db, dir, 'tables/training_sessions');
    assert.equal(sessions.length, 1);
    assert.equal(sessions[0].stop_reason, 'finish_button');
    // Every step the page drew was acknowledged with its frame time (the
    // step F closed may not have been drawn yet).
    const steps = exportTable(server.db, dir, 'tables/training_steps');
    assert.ok(steps.length >= 3, `${steps.length} steps`);
    assertRendered(steps, exportTable(server.db, dir, 'tables/training_renders'), 1);
  } finally {
    await browser.close();
    await server.stop();
  }
});
