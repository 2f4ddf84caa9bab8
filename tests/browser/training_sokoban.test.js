// The trainer's page in a Sokoban block with action suggestion
// (tests/browser/studies/training-sokoban: Q SfAA, input "action", 20 steps
// at a fixed 0.5 s): the arrow pad replaces Reward/Punish, an arrow key and
// an on-screen arrow are sent as `suggest` and stored in
// training_suggestions with the step on screen, a held arrow counts once,
// the reward key does nothing, and each suggestion is confirmed in words;
// the picture is named by what it shows and the step limit has a progress bar.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { freshDir, startServer, launchBrowser, exportTable } from './harness.js';
import { enrol, recordPressSteps, stepAtPress, stepOnScreen, waitForAcks, waitForStepAfter } from './trainer_helpers.js';

const study = join(process.env.CLICKER_SOURCE_DIR, 'tests/browser/studies/training-sokoban');


test('Sokoban block: arrow keys and arrow buttons suggest actions, stored with their steps', async () => {
  const dir = freshDir('training-sokoban');
  const server = await startServer(dir, ['--study', study]);
  const browser = await launchBrowser();
  try {
    const context = await browser.newContext({ viewport: { width: 1024, height: 640 } });
    const page = await context.newPage();
    await recordPressSteps(page);
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await enrol(page, server.url);
    await page.goto(`${server.url}/`);
    // The study shell builds the trainer once it has the participant's phase.
    await page.waitForSelector('#confirm', { state: 'attached' });
    await page.evaluate(() => {
      window.confirmations = [];
      const line = document.querySelector('#confirm');
      new MutationObserver(() => {
        if (line.textContent) window.confirmations.push(line.textContent);
      }).observe(line, { childList: true, characterData: true, subtree: true });
    });
    await waitForStepAfter(page, 0);
    assert.equal(await page.locator('#world').getAttribute('data-domain'), 'sokoban');
    assert.equal(await page.locator('#reward').count(), 0, 'no Reward button in an action block');
    for (const word of ['Up', 'Left', 'Down', 'Right']) {
      assert.equal(await page.getByRole('button', { name: word }).count(), 1, word);
    }
    assert.match(await page.locator('#legend').textContent(), /Suggest the robot's next move/);
    // Named by what it shows; a step limit shows as "Step k of 20" with a progress bar.
    await page.getByRole('img', { name: /^The maze\. The agent is in row \d+, column \d+; the box in row \d+, column \d+; the goal in row \d+, column \d+\.$/ }).waitFor();
    assert.match(await page.locator('#training-steps').textContent(), /^Step \d+ of 20$/);
    assert.equal(await page.getByRole('progressbar').getAttribute('max'), '20');
    assert.equal(await page.getByRole('button', { name: 'Up', exact: true }).getAttribute('aria-keyshortcuts'), 'ArrowUp');

    const keyStep = await stepOnScreen(page);
    await page.keyboard.press('ArrowUp');
    await waitForAcks(page, 1);
    await waitForStepAfter(page, keyStep);
    const buttonStep = await stepOnScreen(page);
    await page.getByRole('button', { name: 'Right' }).click();
    await waitForAcks(page, 2);
    await waitForStepAfter(page, buttonStep);
    const heldStep = await stepOnScreen(page);
    await page.locator('#trainer').focus();
    await page.keyboard.down('ArrowLeft');
    await page.keyboard.down('ArrowLeft');
    await page.keyboard.down('ArrowLeft');
    await page.keyboard.up('ArrowLeft');
    await waitForAcks(page, 3);
    await page.keyboard.press('p'); // not an input of this block
    await page.waitForFunction(() => document.body.dataset.blockEnded === 'true', null, { timeout: 30000 });
    assert.equal(await page.evaluate(() => document.body.dataset.acknowledged), '3');
    assert.deepEqual(await page.evaluate(() => window.confirmations),
                     ['\u2191 Up suggested', '\u2192 Right suggested', '\u2190 Left suggested']);
    assert.deepEqual(errors, []);

    const sessions = exportTable(server.db, dir, 'tables/training_sessions');
    assert.equal(sessions[0].stop_reason, 'step_limit');
    assert.equal(exportTable(server.db, dir, 'tables/training_feedback').length, 0);
    const rows = exportTable(server.db, dir, 'tables/training_suggestions')
      .sort((a, b) => Number(a.client_seq) - Number(b.client_seq));
    assert.deepEqual(rows.map((r) => [r.action, r.input]), [['north', 'key'], ['east', 'button'], ['west', 'key']]);
    for (const [i, read] of [keyStep, buttonStep, heldStep].entries()) {
      // A suggestion names the step on screen at the press.
      assert.equal(Number(rows[i].shown_step), await stepAtPress(page, rows[i]), JSON.stringify(rows[i]));
      assert.ok(Number(rows[i].shown_step) >= read, JSON.stringify(rows[i]));
      // Raza's Algorithm 2: compared with the agent's next action, or with
      // the one after it when the server had already taken the next action
      // before the suggestion arrived (the page had not drawn it yet).
      const ahead = Number(rows[i].credited_step) - Number(rows[i].shown_step);
      assert.ok(ahead === 1 || ahead === 2, JSON.stringify(rows[i]));
    }
    const steps = exportTable(server.db, dir, 'tables/training_steps');
    const byIndex = new Map(steps.map((s) => [Number(s.step_index), s]));
    for (const r of rows) {
      const next = byIndex.get(Number(r.credited_step));
      assert.ok(next, `step ${r.credited_step} has a row`);
      assert.equal(r.matched, next.action === r.action ? '1' : '0', JSON.stringify({ r, next }));
    }
  } finally {
    await browser.close();
    await server.stop();
  }
});
