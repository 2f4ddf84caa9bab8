// The MTurk legacy adapter in chromium (tests/browser/studies/flow-mturk):
// a preview link shows the preview notice and creates nobody; an accepted
// HIT ends with a real form POST to <turkSubmitTo>/mturk/externalSubmit with
// assignmentId and the completion token, which only the MTurk page's CSP
// (form-action widened to MTurk's hosts) lets leave the page. The POST is
// intercepted, so nothing leaves the machine.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { freshDir, startServer, launchBrowser, exportTable } from './harness.js';

const source = process.env.CLICKER_SOURCE_DIR ?? '.';

test('MTurk: preview creates nobody, the end is a form POST to externalSubmit', async () => {
  const dir = freshDir('flow-mturk');
  const server = await startServer(dir, ['--study', join(source, 'tests/browser/studies/flow-mturk'),
                                         '--web', join(source, 'web')]);
  const browser = await launchBrowser();
  try {
    const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
    const posts = [];
    // The answer waits until the completion page has been read: the page
    // posts the form 3 s after it shows, and stays up until MTurk answers.
    let release;
    const released = new Promise((r) => { release = r; });
    await context.route('https://workersandbox.mturk.com/**', async (route) => {
      const request = route.request();
      posts.push({ url: request.url(), method: request.method(), body: request.postData() ?? '' });
      await released;
      return route.fulfill({ status: 200, contentType: 'text/html', body: '<p>mturk</p>' });
    });
    const page = await context.newPage();
    const violations = [];
    page.on('console', (m) => { if (/Content Security Policy/.test(m.text())) violations.push(m.text()); });

    await page.goto(`${server.url}/?assignmentId=ASSIGNMENT_ID_NOT_AVAILABLE&hitId=h1`);
    await page.waitForFunction(() => document.body.dataset.phase === 'preview');
    assert.equal(await page.locator('#phase-title').textContent(), 'This is a preview. Accept the task to take part.');
    assert.equal(await page.locator('#flow-root button, #flow-root input').count(), 0);

    const submitTo = encodeURIComponent('https://workersandbox.mturk.com/');
    const response = await page.goto(`${server.url}/?workerId=W1&assignmentId=A1&hitId=h1&turkSubmitTo=${submitTo}`);
    assert.match(response.headers()['content-security-policy'],
      /form-action 'self' https:\/\/www\.mturk\.com https:\/\/workersandbox\.mturk\.com;/);
    await page.waitForFunction(() => document.body.dataset.phase === 'consent');
    await page.getByRole('button', { name: 'I agree' }).click();
    await page.waitForFunction(() => document.body.dataset.phase === 'completion');
    assert.equal(await page.locator('#completion-code').textContent(), 'CMTURKDONE');
    assert.equal(await page.locator('#mturk-submit').textContent(), 'Submit the HIT');
    release();
    await page.waitForURL('https://workersandbox.mturk.com/**', { timeout: 10000 });

    assert.equal(posts.length, 1);
    assert.equal(posts[0].url, 'https://workersandbox.mturk.com/mturk/externalSubmit');
    assert.equal(posts[0].method, 'POST');
    const fields = new URLSearchParams(posts[0].body);
    assert.equal(fields.get('assignmentId'), 'A1');
    assert.equal(fields.get('completion_code'), 'CMTURKDONE');
    assert.match(fields.get('completion_token') ?? '', /^\d+$/);
    assert.deepEqual(violations, []);

    const participants = exportTable(server.db, dir, 'tables/participants');
    assert.deepEqual(participants.map((p) => [p.source, p.status]), [['mturk', 'completed']]);
  } finally {
    await browser.close();
    await server.stop();
  }
});
