// The thin slice end to end in a real browser: the page shows the agent
// stepping, a click on "Reward" and a press of the Punish key reach SQLite
// with the step index that was on screen, and `clicker export` has both.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { freshDir, startServer, launchBrowser, exportTable } from './harness.js';

test('reward click and punish key land in the exported CSV with their step indexes', async () => {
  const dir = freshDir('training');
  const server = await startServer(dir);
  const browser = await launchBrowser();
  try {
    const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
    await page.goto(`${server.url}/`);
    const canvas = page.locator('#world');
    // Wait for several steps to be drawn.
    await page.waitForFunction(() => Number(document.getElementById('world').dataset.step) >= 2, null,
                               { timeout: 15000 });

    const rewardStep = Number(await canvas.getAttribute('data-step'));
    await page.getByRole('button', { name: 'Reward' }).click();
    await page.waitForFunction(() => document.body.dataset.acknowledged === '1', null, { timeout: 10000 });

    await page.waitForFunction((s) => Number(document.getElementById('world').dataset.step) > s, rewardStep,
                               { timeout: 15000 });
    await page.locator('#trainer').focus();
    const punishStep = Number(await canvas.getAttribute('data-step'));
    await page.keyboard.press('p');
    await page.waitForFunction(() => document.body.dataset.acknowledged === '2', null, { timeout: 10000 });
    const confirm = await page.locator('#confirm').textContent();
    assert.match(confirm ?? '', /Punish sent|^$/);

    // A press names the step on screen at the press: the one read just
    // before, or the next if the agent moved between reading and pressing.
    const rows = exportTable(server.db, dir, 'feedback');
    assert.equal(rows.length, 2);
    const reward = rows.find((r) => r.value === '1');
    const punish = rows.find((r) => r.value === '-1');
    assert.equal(reward.input, 'button');
    assert.ok(Number(reward.step_index) >= rewardStep && Number(reward.step_index) <= rewardStep + 1);
    assert.equal(punish.input, 'key');
    assert.ok(Number(punish.step_index) >= punishStep && Number(punish.step_index) <= punishStep + 1);
  } finally {
    await browser.close();
    await server.stop();
  }
});
