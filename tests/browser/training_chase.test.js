// The trainer's page in a chase-task block (tests/browser/studies/
// training-chase: the robot/battery sprites, an M-0 learner, 20 steps at a
// fixed 0.5 s): the chase renderer draws the field, a Reward click and a
// Punish key are stored with the steps on screen, and the block ends at its
// step limit with one step and one render row per step. The picture is
// named by what it shows. With prefers-reduced-motion a second participant's
// page shows each step as still pictures: no animation frames of its own.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { freshDir, startServer, launchBrowser, exportTable } from './harness.js';
import { assertRendered, enrol, recordPressSteps, stepAtPress, stepOnScreen, waitForStepAfter } from './trainer_helpers.js';

const study = join(process.env.CLICKER_SOURCE_DIR, 'tests/browser/studies/training-chase');
const EDGES = new Set(['north', 'south', 'east', 'west']);


test('chase block: the field is drawn, a click and a key are stored, the block ends at 20 steps', async () => {
  const dir = freshDir('training-chase');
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
    await waitForStepAfter(page, 0);
    assert.equal(await page.locator('#world').getAttribute('data-domain'), 'chase');
    assert.equal(await page.locator('#phase-title').textContent(), 'Teach the robot to chase the batteries away');
    assert.match(await page.locator('#world').getAttribute('aria-label'),
      /^The robot is in the middle of the field\. A battery is coming in at the (top|bottom|left|right) edge\.$/);
    assert.match(await page.locator('#training-steps').textContent(), /^Step \d+ of 20$/);

    // The field's colour (#e3ebdc) near a corner: the chase renderer drew,
    // at the canvas's device-pixel size.
    const probe = await page.evaluate(() => {
      const canvas = document.querySelector('#world');
      const [r, g, b] = canvas.getContext('2d').getImageData(Math.round(canvas.width * 0.06),
                                                             Math.round(canvas.height * 0.94), 1, 1).data;
      return { rgb: [r, g, b], width: canvas.width, shown: Math.round(canvas.clientWidth * devicePixelRatio) };
    });
    assert.deepEqual(probe.rgb, [0xe3, 0xeb, 0xdc]);
    assert.equal(probe.width, probe.shown);

    // Each step is animated (the run, the outcome, the next arrival): the
    // frames drawn while one step is on screen are not all the same picture
    // (a renderer that only draws each state would give one per step). A
    // step counts if it was sampled from its first frame (not the one
    // already on screen) and for at least 6 frames; the best of up to 8
    // steps is taken (a starved renderer, or a step with little to show).
    const pictures = await page.evaluate(() => new Promise((resolve) => {
      const canvas = document.querySelector('#world');
      const ctx = canvas.getContext('2d');
      let step = canvas.dataset.step;
      let whole = false; // sampled since the step appeared
      let frames = 0;
      let seen = new Set();
      let changes = 0;
      let best = 0;
      const frame = () => {
        if (canvas.dataset.step !== step) {
          if (whole && frames >= 6) best = Math.max(best, seen.size);
          changes += 1;
          if (best >= 3 || changes > 8) { resolve(best); return; }
          whole = true;
          step = canvas.dataset.step;
          frames = 0;
          seen = new Set();
        }
        const data = ctx.getImageData(0, 0, canvas.width, canvas.height).data;
        let hash = 0;
        for (let i = 0; i < data.length; i += 61) hash = (hash * 31 + data[i]) | 0;
        seen.add(hash);
        frames += 1;
        requestAnimationFrame(frame);
      };
      requestAnimationFrame(frame);
    }));
    assert.ok(pictures >= 3, `${pictures} distinct pictures while one step was on screen`);

    const clickStep = await stepOnScreen(page);
    await page.getByRole('button', { name: 'Reward', exact: true }).click();
    await waitForStepAfter(page, clickStep);
    const keyStep = await stepOnScreen(page);
    await page.keyboard.press('n');
    await page.waitForFunction(() => document.body.dataset.blockEnded === 'true', null, { timeout: 30000 });
    assert.equal(await page.evaluate(() => document.body.dataset.acknowledged), '2');
    assert.deepEqual(errors, []);

    const sessions = exportTable(server.db, dir, 'tables/training_sessions');
    assert.equal(sessions.length, 1);
    assert.equal(sessions[0].stop_reason, 'step_limit');
    const steps = exportTable(server.db, dir, 'tables/training_steps');
    assert.deepEqual(steps.map((s) => Number(s.step_index)).sort((a, b) => a - b), [...Array(20).keys()]);
    for (const s of steps) assert.ok(EDGES.has(s.action), `action ${s.action}`);
    assertRendered(steps, exportTable(server.db, dir, 'tables/training_renders'));

    const feedback = exportTable(server.db, dir, 'tables/training_feedback')
      .sort((a, b) => Number(a.client_seq) - Number(b.client_seq));
    assert.equal(feedback.length, 2);
    assert.deepEqual(feedback.map((r) => [r.value, r.input]), [['1', 'button'], ['-1', 'key']]);
    // A press names the step on screen at the press.
    for (const [i, read] of [clickStep, keyStep].entries()) {
      const shown = Number(feedback[i].shown_step);
      assert.equal(shown, await stepAtPress(page, feedback[i]), JSON.stringify(feedback[i]));
      assert.ok(shown >= read, JSON.stringify(feedback[i]));
    }

    // prefers-reduced-motion: the steps are still pictures, so the page asks
    // for about one animation frame a step (its own, to draw and time the
    // step), where the animated field asks for dozens.
    const calm = await browser.newContext({ viewport: { width: 1280, height: 720 }, reducedMotion: 'reduce' });
    const still = await calm.newPage();
    await still.addInitScript(() => {
      window.frameRequests = 0;
      const request = window.requestAnimationFrame.bind(window);
      // Only the page's own requests (the test's waits poll by animation frame too).
      window.requestAnimationFrame = (callback) => {
        if (/\/js\/training\//.test(new Error().stack ?? '')) window.frameRequests += 1;
        return request(callback);
      };
    });
    await enrol(still, server.url);
    await still.goto(`${server.url}/`);
    await waitForStepAfter(still, 1);
    const [fromStep, fromFrames] = await still.evaluate(() => [Number(document.querySelector('#world').dataset.step), window.frameRequests]);
    await waitForStepAfter(still, fromStep + 3);
    const [toStep, toFrames] = await still.evaluate(() => [Number(document.querySelector('#world').dataset.step), window.frameRequests]);
    const perStep = (toFrames - fromFrames) / (toStep - fromStep);
    assert.ok(perStep <= 2, `${perStep} animation frames a step with reduced motion`);
    await calm.close();
  } finally {
    await browser.close();
    await server.stop();
  }
});
