// The thin slice end to end through the study flow, in a real browser: a
// direct-link participant consents and answers the background survey through
// the participant API (flow.test.js drives those pages), then the page
// resumes by cookie at the training phase and runs the block: the agent steps, a click on
// "Reward" and a press of the Punish key reach SQLite with the step index
// that was on screen, and `clicker export` has both.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { freshDir, startServer, launchBrowser, exportTable } from './harness.js';
import { recordPressSteps, stepAtPress } from './trainer_helpers.js';

const background = {
  age: 30, gender: 'woman', dog_ownership: 'never', training_experience: 'none',
  attention_1: '1', games: '3',
};

test('reward click and punish key land in the exported CSV with their step indexes', async () => {
  const dir = freshDir('flow-training');
  const server = await startServer(dir, ['--study', `${process.env.CLICKER_SOURCE_DIR}/tests/fixtures/one-block-study`]);
  const browser = await launchBrowser();
  try {
    const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
    const page = await context.newPage();
    await recordPressSteps(page);
    // page.request shares the context's cookies, so the participant cookie
    // set here is the one the page's WebSocket presents.
    const start = await page.request.post(`${server.url}/api/participants`, { data: { query: '' } });
    assert.equal(start.status(), 200, await start.text());
    const consent = await page.request.post(`${server.url}/api/phases/0`, { data: { agree: true } });
    assert.equal(consent.status(), 200, await consent.text());
    const survey = await page.request.post(`${server.url}/api/phases/1`,
      { data: { answers: background, time_on_page_ms: 5000, paste_events: [] } });
    assert.equal(survey.status(), 200, await survey.text());
    assert.equal((await survey.json()).view.phase.type, 'training');

    await page.goto(`${server.url}/`);
    const canvas = page.locator('canvas').first();
    await page.waitForFunction(() => Number(document.querySelector('canvas')?.dataset.step) >= 2, null,
                               { timeout: 20000 });
    const rewardStep = Number(await canvas.getAttribute('data-step'));
    await page.getByRole('button', { name: 'Reward' }).click();
    await page.waitForFunction(() => document.body.dataset.acknowledged === '1', null, { timeout: 10000 });

    await page.waitForFunction((s) => Number(document.querySelector('canvas')?.dataset.step) > s, rewardStep,
                               { timeout: 20000 });
    const punishStep = Number(await canvas.getAttribute('data-step'));
    await page.keyboard.press('n'); // the default study's punish key; the trainer area has focus
    await page.waitForFunction(() => document.body.dataset.acknowledged === '2', null, { timeout: 10000 });

    // A press names the step on screen at the press (at least the one the
    // test read before pressing).
    const rows = exportTable(server.db, dir, 'tables/training_feedback');
    assert.equal(rows.length, 2);
    const reward = rows.find((r) => r.value === '1');
    const punish = rows.find((r) => r.value === '-1');
    assert.equal(reward.input, 'button');
    assert.equal(Number(reward.shown_step), await stepAtPress(page, reward), JSON.stringify(reward));
    assert.ok(Number(reward.shown_step) >= rewardStep, JSON.stringify(reward));
    assert.equal(punish.input, 'key');
    assert.equal(Number(punish.shown_step), await stepAtPress(page, punish), JSON.stringify(punish));
    assert.ok(Number(punish.shown_step) >= punishStep, JSON.stringify(punish));
  } finally {
    await browser.close();
    await server.stop();
  }
});
