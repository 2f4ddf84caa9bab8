// The need-for-speed tutorial on the trainer's page (issue 15), on the test
// study tests/browser/studies/tutorial-cleanup: the shipped tutorial block
// at 0.4 s a step, prompts waiting 6 s, Finish from step 6. The page says it
// is a tutorial and counts steps; each prompt comes with a step that did
// what it describes (checked against the dog's states from the WebSocket),
// shows the study's rich text (no Markdown), holds the dog until the asked
// press, then says what was right; the dog standing still says it waits for
// feedback; the picture is named by what it shows. Finish before the
// minimum is recorded and refused; after it, a modal dialog asks (Escape
// keeps training, "Yes, finish" ends it). The completion page of a direct
// link has a copy button and no word of Prolific. Rows through `clicker export`.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { freshDir, startServer, launchBrowser, exportTable } from './harness.js';
import { roomDistances } from './trainer_helpers.js';

const study = join(process.env.CLICKER_SOURCE_DIR, 'tests/browser/studies/tutorial-cleanup');

function watchFrames(page) {
  const frames = [];
  page.on('websocket', (ws) => ws.on('framereceived', (f) => {
    try { frames.push(JSON.parse(f.payload)); } catch { /* not JSON */ }
  }));
  return frames;
}

const stepCount = async (page) => Number((await page.locator('#training-steps').textContent()).replace(/\D+/g, ''));

test('the tutorial follows the dog, waits for the asked press, and Finish asks first', async () => {
  const dir = freshDir('tutorial');
  const server = await startServer(dir, ['--study', study]);
  const browser = await launchBrowser();
  try {
    const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
    await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: server.url });
    const page = await context.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    const frames = watchFrames(page);
    await page.goto(`${server.url}/`);
    await page.getByRole('button', { name: 'I agree' }).click();

    // One heading, the command; the page says it is a tutorial and counts steps.
    const heading = page.getByRole('heading', { level: 1 });
    await heading.filter({ hasText: 'Move to the blue room' }).waitFor();
    assert.equal(await page.locator('h1').count(), 1);
    assert.equal(await page.locator('#training-block').textContent(), 'Tutorial');
    const prompt = page.locator('#tutorial-prompt');
    await prompt.getByText('This is a tutorial.', { exact: false }).waitFor();
    assert.equal(await prompt.getAttribute('data-state'), 'shown', 'the first prompt asks for nothing');
    assert.match(await page.locator('#training-steps').textContent(), /^Step [12]$/);

    // Finish before the minimum: not yet available, says from when, no dialog.
    const finish = page.getByRole('button', { name: 'Finish training', exact: true });
    assert.equal(await finish.getAttribute('aria-disabled'), 'true');
    await finish.focus(); // a button marked unavailable (aria-disabled) is still pressed, so the attempt is seen
    await page.keyboard.press('Enter');
    await page.getByText('You can finish training from step 6 on.').waitFor();
    assert.equal(await page.getByRole('dialog').count(), 0);
    await page.locator('#trainer').focus();

    // The prompts, in the order the dog makes them happen.
    const distance = roomDistances(frames.find((f) => f.type === 'welcome').environment, 'blue');
    const stateBefore = (index) => {
      const earlier = frames.filter((f) => f.type === 'step' && f.index < index).at(-1);
      return earlier ? earlier.state.agent : frames.find((f) => f.type === 'welcome').state.agent;
    };
    const seen = new Set();
    const deadline = Date.now() + 60000;
    while (!seen.has('finish')) {
      assert.ok(Date.now() < deadline, `the tutorial reached its finish prompt (seen: ${[...seen]})`);
      const step = frames.find((f) => f.type === 'step' && f.prompt && !seen.has(f.prompt.id));
      if (!step) {
        await page.waitForTimeout(50);
        continue;
      }
      const { id, ask } = step.prompt;
      seen.add(id);
      const before = distance(stateBefore(step.index));
      const after = distance(step.state.agent);
      if (id === 'reward') assert.ok(after < before, `the reward prompt came with a move towards the room (${before} -> ${after})`);
      if (id === 'punish') assert.ok(after > before, `the punish prompt came with a move away from the room (${before} -> ${after})`);
      if (id === 'finish') assert.equal(after, 0, 'the finish prompt came when the dog was in the room');
      await page.waitForFunction((s) => Number(document.querySelector('#world')?.dataset.step) >= s, step.index);
      if (ask === 'reward' || ask === 'punish') {
        // Rich text: the button's name in bold, no Markdown asterisks.
        const word = ask === 'reward' ? 'Reward' : 'Punish';
        await prompt.locator('strong', { hasText: word }).waitFor();
        assert.equal(await prompt.getAttribute('data-state'), 'asking');
        assert.ok(!(await prompt.textContent()).includes('**'), await prompt.textContent());
        // The dog waits for the press: no new step for well over an interval.
        const shown = await stepCount(page);
        await page.waitForTimeout(1500);
        assert.equal(await stepCount(page), shown, `the dog waited at step ${shown} for ${word}`);
        await page.keyboard.press(ask === 'reward' ? 'p' : 'n');
        await prompt.getByText('Right:', { exact: false }).waitFor();
        assert.equal(await prompt.getAttribute('data-state'), 'done');
      }
    }
    assert.ok(seen.has('finish'), `prompts seen: ${[...seen]}`);
    assert.ok(seen.has('punish') || seen.has('reward'), `prompts seen: ${[...seen]}`);
    await prompt.getByText('The dog is in the blue room.', { exact: false }).waitFor();

    // In the room the dog stands still: the page says it waits, and the steps go on.
    await page.getByText('The dog has stopped and is waiting for your feedback.').waitFor();
    const waitingAt = await stepCount(page);
    await page.waitForFunction((s) => Number(document.querySelector('#world')?.dataset.step) + 1 > s, waitingAt);
    // The picture says what it shows.
    assert.match(await page.locator('#world').getAttribute('aria-label'), /^The dog is in the blue room, facing (up|down|left|right)\.$/);
    await page.getByRole('img', { name: /The dog is in the blue room/ }).waitFor();

    // Finish now asks in a modal dialog; Escape keeps training.
    assert.equal(await finish.getAttribute('aria-disabled'), 'false');
    await finish.click();
    const dialog = page.getByRole('dialog', { name: 'Finish training?' });
    await dialog.waitFor();
    assert.equal(await page.evaluate(() => document.activeElement.id), 'finish-confirm');
    await page.keyboard.press('Escape');
    await dialog.waitFor({ state: 'hidden' });
    const after = await stepCount(page);
    await page.waitForFunction((s) => Number(document.querySelector('#world')?.dataset.step) + 1 > s, after);
    await finish.click();
    await dialog.getByRole('button', { name: 'Yes, finish' }).click();

    // The completion page of a direct link: the code with a copy button, no Prolific.
    await page.getByRole('heading', { level: 1, name: 'Thank you' }).waitFor({ timeout: 15000 });
    assert.equal(await page.locator('h1').count(), 1);
    assert.equal(await page.locator('#completion-code').textContent(), 'CTUTDONE');
    assert.ok(!(await page.locator('body').textContent()).includes('Prolific'), await page.locator('body').textContent());
    await page.getByRole('button', { name: 'Copy the code' }).click();
    await page.getByText('The code is copied.').waitFor();
    assert.equal(await page.evaluate(() => navigator.clipboard.readText()), 'CTUTDONE');
    assert.deepEqual(errors, []);

    const prompts = Object.fromEntries(exportTable(server.db, dir, 'tables/training_tutorial_prompts')
      .map((r) => [r.prompt_id, r]));
    for (const id of seen) assert.ok(prompts[id], `a row for prompt ${id}`);
    for (const id of ['reward', 'punish']) if (prompts[id]) assert.equal(prompts[id].outcome, 'done', JSON.stringify(prompts[id]));
    assert.equal(prompts.finish.outcome, 'done');
    const finishes = exportTable(server.db, dir, 'tables/training_finish_requests')
      .sort((a, b) => Number(a.client_seq) - Number(b.client_seq));
    assert.deepEqual(finishes.map((r) => r.accepted), ['0', '1']);
    assert.ok(Number(finishes[0].steps_shown) < 6, JSON.stringify(finishes[0]));
    const pauses = exportTable(server.db, dir, 'tables/training_pauses');
    assert.deepEqual(pauses.map((p) => p.reason), ['confirm', 'confirm'], JSON.stringify(pauses));
    const sessions = exportTable(server.db, dir, 'tables/training_sessions');
    assert.equal(sessions[0].stop_reason, 'finish_button');
  } finally {
    await browser.close();
    await server.stop();
  }
});
