// The study shell around the trainer's page, in a real browser under the
// strict CSP: a direct-link participant consents, the shell hands the
// training phase to runTrainingPhase, the agent steps until the block's
// step limit, and once the server says the block ended (after its outcome
// committed) the shell asks for the next phase and shows the completion,
// with the code and no redirect (a direct link goes nowhere).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { freshDir, startServer, launchBrowser, exportTable } from './harness.js';

const source = process.env.CLICKER_SOURCE_DIR ?? '.';

test('the shell runs the training block and moves on to the completion when it ends', async () => {
  const dir = freshDir('training');
  const server = await startServer(dir, ['--study', join(source, 'tests/browser/studies/flow-training'),
                                         '--web', join(source, 'web')]);
  const browser = await launchBrowser();
  try {
    const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    let sockets = 0;
    page.on('websocket', () => { sockets += 1; });
    // The block is four quick steps: record what the page showed as it
    // happens, rather than hoping to poll while the trainer is up.
    await page.addInitScript(() => {
      window.seen = { phases: [], steps: [] };
      new MutationObserver((records) => {
        for (const r of records) {
          const value = r.target.getAttribute(r.attributeName);
          if (r.attributeName === 'data-phase') window.seen.phases.push(value);
          else if (r.target.matches('canvas.world')) window.seen.steps.push(Number(value));
        }
      }).observe(document, { subtree: true, attributes: true, attributeFilter: ['data-phase', 'data-step'] });
    });
    await page.goto(`${server.url}/`);
    await page.getByRole('button', { name: 'I agree' }).click();
    await page.waitForFunction(() => document.body.dataset.phase === 'completion', null, { timeout: 20000 });
    const seen = await page.evaluate(() => window.seen);
    assert.ok(seen.phases.includes('training'), JSON.stringify(seen));
    // (the last step may come together with the block's end under load)
    assert.ok(Math.max(...seen.steps) >= 1, `the agent stepped on the page: ${JSON.stringify(seen)}`);
    assert.equal(await page.evaluate(() => document.body.dataset.blockEnded), 'true');
    assert.equal(await page.locator('#completion-code').textContent(), 'CTRAINDONE');
    assert.equal(await page.locator('#continue-link').count(), 0, 'a direct link has nowhere to go');
    assert.equal(sockets, 1);
    assert.deepEqual(errors, []);
    const sessions = exportTable(server.db, dir, 'tables/training_sessions');
    assert.equal(sessions.length, 1);
    assert.equal(sessions[0].stop_reason, 'step_limit');
    const results = exportTable(server.db, dir, 'tables/phase_results').map((r) => r.phase_type);
    assert.deepEqual(results, ['consent', 'training']);
  } finally {
    await browser.close();
    await server.stop();
  }
});
