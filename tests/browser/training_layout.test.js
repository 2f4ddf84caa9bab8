// The trainer's page layout at 1280x720, on a narrow laptop screen
// (1024x640) and at 200% zoom of a 1280x720 screen (640x360 CSS pixels):
// the whole trainer (world, Reward, Punish, Finish, key legend,
// confirmation line) fits without scrolling, the picture scaled to the
// height left, nothing moves while the agent
// steps or a press is confirmed (same boxes; no layout-shift entries from
// the Layout Instability API), and the focused training area shows its
// focus outline.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { freshDir, startServer, launchBrowser } from './harness.js';
import { stepOnScreen, waitForStepAfter } from './trainer_helpers.js';

const study = join(process.env.CLICKER_SOURCE_DIR, 'tests/browser/studies/training-cleanup');
const REGIONS = ['#world', '#reward', '#punish', '#finish', '#legend', '#confirm', '#training-steps', '#phase-title',
                 '#tutorial-prompt'];

const boxes = (page) => page.evaluate((ids) => Object.fromEntries(ids.map((id) => {
  const r = document.querySelector(id).getBoundingClientRect();
  return [id, [r.x, r.y, r.width, r.height].map((v) => Math.round(v * 10) / 10)];
})), REGIONS);

for (const [width, height] of [[1280, 720], [1024, 640], [640, 360]]) {
  test(`at ${width}x${height} the trainer fits and nothing moves while the agent steps`, async () => {
    const dir = freshDir('training-layout');
    const server = await startServer(dir, ['--study', study]);
    const browser = await launchBrowser();
    try {
      const context = await browser.newContext({ viewport: { width, height } });
      const page = await context.newPage();
      const start = await page.request.post(`${server.url}/api/participants`, { data: { query: '' } });
      assert.equal(start.status(), 200, await start.text());
      const consent = await page.request.post(`${server.url}/api/phases/0`, { data: { agree: true } });
      assert.equal(consent.status(), 200, await consent.text());
      await page.goto(`${server.url}/`);
      await waitForStepAfter(page, 0);
      await page.evaluate(() => {
        window.shifts = [];
        new PerformanceObserver((list) => {
          for (const entry of list.getEntries()) window.shifts.push(entry.value);
        }).observe({ type: 'layout-shift' });
      });
      const before = await boxes(page);
      for (const [id, [x, y, w, h]] of Object.entries(before)) {
        assert.ok(w > 0 && h > 0, `${id} is shown`);
        assert.ok(x >= 0 && y >= 0 && x + w <= width && y + h <= height, `${id} ${[x, y, w, h]} inside ${width}x${height}`);
      }
      assert.ok(await page.evaluate(() => document.documentElement.scrollHeight <= innerHeight), 'no scrolling');
      // The picture is scaled to the room left, never squeezed out.
      assert.ok(before['#world'][3] >= height * 0.45, `the world is ${before['#world'][3]} px high at ${width}x${height}`);
      const outline = await page.evaluate(() => getComputedStyle(document.activeElement).outlineStyle);
      assert.equal(await page.evaluate(() => document.activeElement.id), 'trainer');
      assert.notEqual(outline, 'none');

      // Three steps and a confirmed press later, every region is where it was.
      let step = await stepOnScreen(page);
      await page.keyboard.press('p');
      for (let i = 0; i < 3; i += 1) {
        await waitForStepAfter(page, step);
        step = await stepOnScreen(page);
        assert.deepEqual(await boxes(page), before, `after step ${step}`);
      }
      assert.deepEqual(await page.evaluate(() => window.shifts), []);
    } finally {
      await browser.close();
      await server.stop();
    }
  });
}
