// The trainer's page module in a real browser, without a participant: the
// module loads under the strict CSP, builds the trainer, connects, and shows
// the server's refusal (close 4001) in its status line instead of retrying.
// (A full block through the study flow needs the study engine's shell; see
// the training-session report.)
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { freshDir, startServer, launchBrowser } from './harness.js';

test('without a participant the trainer page shows the refusal and does not retry', async () => {
  const dir = freshDir('training');
  const server = await startServer(dir);
  const browser = await launchBrowser();
  try {
    const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    let sockets = 0;
    page.on('websocket', () => { sockets += 1; });
    await page.goto(`${server.url}/`);
    await page.waitForFunction(() => document.body.dataset.blockError !== undefined, null, { timeout: 10000 });
    const status = await page.locator('#connection').textContent();
    assert.match(status ?? '', /no participant/);
    assert.equal(await page.locator('#reward').isDisabled(), true);
    await page.waitForTimeout(1500);
    assert.equal(sockets, 1, 'a refused connection is not retried');
    assert.deepEqual(errors, []);
  } finally {
    await browser.close();
    server.stop();
  }
});
