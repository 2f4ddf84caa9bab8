// A reload mid-block continues the same session (issue 7, "Resume"): the
// page gets the same session id and the step it was on, draws it, and a
// press after the reload is stored under a new sequence number (the
// welcome's next_seq), so nothing stored before is overwritten or counted
// twice. Steps stay one row per index.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { freshDir, startServer, launchBrowser, exportTable } from './harness.js';
import { enrol, stepOnScreen, waitForStepAfter } from './trainer_helpers.js';

const study = join(process.env.CLICKER_SOURCE_DIR, 'tests/browser/studies/training-cleanup');


test('a reload continues the same session, and presses before and after it are each stored once', async () => {
  const dir = freshDir('training-resume');
  const server = await startServer(dir, ['--study', study]);
  const browser = await launchBrowser();
  try {
    const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
    const page = await context.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await enrol(page, server.url);
    await page.goto(`${server.url}/`);
    await waitForStepAfter(page, 0);
    await page.getByRole('button', { name: 'Reward' }).click();
    await page.waitForFunction(() => document.body.dataset.acknowledged === '1', null, { timeout: 10000 });
    const session = await page.evaluate(() => document.body.dataset.sessionId);
    const stepBefore = await stepOnScreen(page);

    await page.reload();
    await page.waitForFunction(() => document.body.dataset.sessionId !== undefined, null, { timeout: 20000 });
    assert.equal(await page.evaluate(() => document.body.dataset.sessionId), session, 'the same session');
    await page.waitForFunction((s) => Number(document.querySelector('#world').dataset.step ?? -1) >= s, stepBefore,
                               { timeout: 20000 });
    const stepAfter = await stepOnScreen(page);
    await waitForStepAfter(page, stepAfter);
    await page.keyboard.press('n');
    await page.waitForFunction(() => document.body.dataset.acknowledged === '1', null, { timeout: 10000 });
    await page.keyboard.press('f');
    await page.getByRole('dialog', { name: 'Finish training?' }).waitFor(); // Finish asks first; Enter confirms
    await page.keyboard.press('Enter');
    await page.waitForFunction(() => document.body.dataset.blockEnded === 'true', null, { timeout: 10000 });
    assert.deepEqual(errors, []);

    const sessions = exportTable(server.db, dir, 'tables/training_sessions');
    assert.equal(sessions.length, 1);
    assert.equal(sessions[0].session_id, session);
    assert.equal(sessions[0].stop_reason, 'finish_button');
    const feedback = exportTable(server.db, dir, 'tables/training_feedback')
      .sort((a, b) => Number(a.client_seq) - Number(b.client_seq));
    assert.deepEqual(feedback.map((r) => [r.client_seq, r.value, r.input]), [['0', '1', 'button'], ['1', '-1', 'key']]);
    assert.ok(Number(feedback[1].shown_step) > Number(feedback[0].shown_step));
    const indexes = exportTable(server.db, dir, 'tables/training_steps').map((s) => Number(s.step_index))
      .sort((a, b) => a - b);
    assert.deepEqual(indexes, [...Array(indexes.length).keys()], 'one row per step, none missing');
    assert.ok(indexes.length > stepBefore);
  } finally {
    await browser.close();
    await server.stop();
  }
});
