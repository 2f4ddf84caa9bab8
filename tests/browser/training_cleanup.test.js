// The trainer's page in a Cleanup-world block (tests/browser/studies/
// training-cleanup: 0.5 s fixed steps, keys P/N/F, finish allowed): a
// Reward click, a Punish key, a held Reward key that counts once, focus
// leaving the training area (a blur, a click elsewhere on the page), which
// pauses the block with its reason instead of dropping the keys, each press
// confirmed with an icon and a word, the buttons named by their words (the
// key in aria-keyshortcuts), the picture named by what it shows (the dog
// facing the way it moved), and the Finish key, which asks for confirmation
// before it ends the block. The rows are read back through `clicker export`.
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
    const frames = [];
    page.on('websocket', (ws) => ws.on('framereceived', (f) => {
      try { frames.push(JSON.parse(f.payload)); } catch { /* not JSON */ }
    }));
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

    // Named by their words; the key hint is no part of the name.
    const reward = page.getByRole('button', { name: 'Reward', exact: true });
    const punish = page.getByRole('button', { name: 'Punish', exact: true });
    assert.equal(await reward.getAttribute('aria-keyshortcuts'), 'P');
    assert.equal(await punish.getAttribute('aria-keyshortcuts'), 'N');
    assert.equal(await page.getByRole('button', { name: 'Finish training', exact: true }).getAttribute('aria-keyshortcuts'), 'F');
    // The picture is named by what it shows: the dog's room and the objects'.
    const picture = await page.locator('#world').getAttribute('aria-label');
    assert.match(picture, /^The dog is in the (red|green|blue|yellow|purple) room, facing (up|down|left|right)\./);
    assert.match(picture, /The red bag is in the \w+ room\./);
    assert.match(picture, /The red chair is in the \w+ room\./);

    const clickStep = await stepOnScreen(page);
    await reward.click();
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

    // The dog faces the way it last moved.
    const words = { north: 'up', south: 'down', east: 'right', west: 'left' };
    const [shownStep, named] = await page.evaluate(() => {
      const world = document.querySelector('#world');
      return [Number(world.dataset.step), world.getAttribute('aria-label')];
    });
    const moved = frames.filter((f) => f.type === 'step' && f.index <= shownStep && words[f.action]).at(-1);
    if (moved) assert.match(named, new RegExp(`facing ${words[moved.action]}\\.`), JSON.stringify(moved));

    // Focus leaves the training area: the block pauses and says why; the
    // keys pressed meanwhile do not count, and the participant sees it.
    const overlay = page.locator('#pause-overlay');
    await page.evaluate(() => document.activeElement.blur());
    await overlay.getByText('Paused').waitFor();
    await overlay.getByText('the training area lost focus', { exact: false }).waitFor();
    await page.keyboard.press('p');
    await page.keyboard.press('n');
    await page.waitForTimeout(1200);
    assert.equal(await page.evaluate(() => document.body.dataset.acknowledged), '3');
    await page.getByRole('button', { name: 'Click to continue' }).click();
    await overlay.waitFor({ state: 'hidden' });
    // A click elsewhere on the page pauses the same way.
    await page.mouse.click(5, 5);
    await overlay.getByText('Paused').waitFor();
    await page.getByRole('button', { name: 'Click to continue' }).click();
    await overlay.waitFor({ state: 'hidden' });

    // F asks for confirmation (a modal dialog, keyboard operable); Enter confirms.
    await page.locator('#trainer').focus();
    await page.keyboard.press('f');
    const dialog = page.getByRole('dialog', { name: 'Finish training?' });
    await dialog.waitFor();
    await page.keyboard.press('Enter');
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
    // Both focus losses and the confirmation are stored pauses, with their reasons.
    const pauses = exportTable(server.db, dir, 'tables/training_pauses').map((p) => p.reason);
    assert.deepEqual(pauses, ['focus', 'focus', 'confirm'], JSON.stringify(pauses));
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
