// The device check on the consent page (issue 14, item 4), in chromium, on
// tests/browser/studies/device-gate (requirements: a 1000x600 window, a fine
// pointer, a desktop browser, 20 frames/s). A window too small ends before
// consent, without a click, on the requirements page with its own code; a
// large one consents as usual. Both leave the measured facts in
// participants.csv, and only the second a consent.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { freshDir, startServer, launchBrowser, exportTable } from './harness.js';

const studyDir = join(process.env.CLICKER_SOURCE_DIR ?? '.', 'tests/browser/studies/device-gate');
const webDir = join(process.env.CLICKER_SOURCE_DIR ?? '.', 'web');

async function phaseShown(page, type) {
  await page.waitForFunction((t) => document.body.dataset.phase === t && document.querySelector('#phase-title'),
    type, { timeout: 15000 });
}

test('a window below the study\'s minimum ends before consent; a large one consents, both measured', async () => {
  const dir = freshDir('device');
  const server = await startServer(dir, ['--study', studyDir, '--web', webDir]);
  const browser = await launchBrowser();
  try {
    const small = await (await browser.newContext({ viewport: { width: 800, height: 600 } })).newPage();
    await small.route('https://app.prolific.com/**', (route) => route.fulfill({ status: 200, body: 'prolific' }));
    await small.goto(`${server.url}/?PROLIFIC_PID=small-window&STUDY_ID=s&SESSION_ID=a`);
    await phaseShown(small, 'outcome');
    assert.equal(await small.locator('#completion-code').textContent(), 'CDEVICE');
    assert.match(await small.locator('main').textContent(), /needs a larger window/);

    const large = await (await browser.newContext({ viewport: { width: 1280, height: 720 } })).newPage();
    await large.goto(`${server.url}/?PROLIFIC_PID=large-window&STUDY_ID=s&SESSION_ID=b`);
    await phaseShown(large, 'consent');
    await large.locator('#consent-agree').click();
    await phaseShown(large, 'colour_vision');

    const rows = exportTable(server.db, dir, 'participants');
    const byWidth = Object.fromEntries(rows.map((r) => [r.viewport_width, r]));
    const gated = byWidth['800'];
    const passed = byWidth['1280'];
    assert.ok(gated && passed, JSON.stringify(rows.map((r) => r.viewport_width)));
    assert.equal(gated.status, 'screened_out');
    assert.equal(gated.requirements_unmet, '["min_viewport"]');
    assert.equal(gated.consent_agreed, '');
    assert.equal(gated.cell, '');
    assert.equal(passed.status, 'active');
    assert.equal(passed.requirements_unmet, '[]');
    assert.equal(passed.consent_agreed, '1');
    for (const r of [gated, passed]) {
      assert.match(r.user_agent, /Chrome/);
      assert.equal(r.viewport_height, r === gated ? '600' : '720');
      assert.ok(Number(r.device_pixel_ratio) > 0);
      // Headless chromium draws at about 60 frames a second.
      assert.ok(Number(r.frame_interval_ms) > 5 && Number(r.frame_interval_ms) < 50, r.frame_interval_ms);
      assert.ok(Number(r.frames_measured) >= 30, r.frames_measured);
      assert.equal(r.visibility_api, '1');
      assert.equal(r.any_fine_pointer, '1');
    }
  } finally {
    await browser.close();
    await server.stop();
  }
});
