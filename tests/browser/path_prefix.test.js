// A study served under a path prefix, as several studies behind one Caddy
// are (deploy/Caddyfile: handle_path /s/<name>/* strips the prefix): a
// proxy here does the same, and answers 404 to anything outside the
// prefix. A Prolific participant goes through consent, an instructions page
// with a study image, a training block over the WebSocket and the
// completion; a researcher signs in and opens the dashboard with its plots.
// Every request stays under the prefix, none fails, and the cookies are
// scoped to it (serve --path-prefix).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { cpSync, readFileSync, writeFileSync, mkdirSync } from 'node:fs';
import { createServer, request as httpRequest } from 'node:http';
import { connect } from 'node:net';
import { join } from 'node:path';
import { freshDir, startServer, launchBrowser, clickerBinary } from './harness.js';

const prefix = '/s/prefix-study/';
const password = 'a long enough password';

// consent, instructions (with an image), a short fast training block, completion.
function prefixStudy(dir) {
  const source = process.env.CLICKER_SOURCE_DIR;
  const folder = join(dir, 'study');
  cpSync(join(source, 'tests', 'fixtures', 'one-block-study'), folder, { recursive: true });
  mkdirSync(join(folder, 'images'));
  cpSync(join(source, 'tests', 'browser', 'studies', 'flow-basic', 'images', 'rooms.png'), join(folder, 'images', 'rooms.png'));
  writeFileSync(join(folder, 'texts', 'rooms.md'), '# The rooms\n\n![A house with a blue and a green room](images/rooms.png)\n');
  const study = JSON.parse(readFileSync(join(folder, 'study.json'), 'utf8'));
  const training = study.phases.find((p) => p.type === 'training');
  training.block.speed = { model: 'fixed', interval_ms: 300 };
  training.block.stop = { finish_button: true, max_steps: 400 };
  study.phases = [study.phases.find((p) => p.type === 'consent'),
    { type: 'instructions', id: 'rooms', title: 'The rooms', pages: ['texts/rooms.md'] },
    training, study.phases.find((p) => p.type === 'completion')];
  writeFileSync(join(folder, 'study.json'), JSON.stringify(study, null, 1));
  return folder;
}

// What Caddy's handle_path does: requests under the prefix go to the
// server without it (WebSocket upgrades too); anything else is a 404.
function prefixProxy(target) {
  const strip = (url) => (url.startsWith(prefix) ? `/${url.slice(prefix.length)}` : null);
  const outside = [];
  const server = createServer((req, res) => {
    const path = strip(req.url);
    if (path === null) {
      // Chromium asks the origin for /favicon.ico by itself; the pages do not.
      if (req.url !== '/favicon.ico') outside.push(req.url);
      res.writeHead(404).end('outside the prefix');
      return;
    }
    const upstream = httpRequest({ host: '127.0.0.1', port: target.port, path, method: req.method, headers: req.headers },
      (answer) => { res.writeHead(answer.statusCode, answer.headers); answer.pipe(res); });
    upstream.on('error', () => res.destroy());
    req.pipe(upstream);
  });
  server.on('upgrade', (req, socket, head) => {
    const path = strip(req.url);
    if (path === null) {
      outside.push(req.url);
      socket.end('HTTP/1.1 404 Not Found\r\n\r\n');
      return;
    }
    const upstream = connect(target.port, '127.0.0.1', () => {
      const headers = Object.entries(req.headers).map(([k, v]) => `${k}: ${v}\r\n`).join('');
      upstream.write(`${req.method} ${path} HTTP/1.1\r\n${headers}\r\n`);
      upstream.write(head);
      upstream.pipe(socket);
      socket.pipe(upstream);
    });
    upstream.on('error', () => socket.destroy());
    socket.on('error', () => upstream.destroy());
  });
  return new Promise((resolve) => {
    server.listen(0, '127.0.0.1', () => resolve({
      url: `http://127.0.0.1:${server.address().port}`,
      outside,
      close: () => new Promise((done) => { server.closeAllConnections(); server.close(done); }),
    }));
  });
}

// Page errors, answers of 400 and above, and requests to the study that did
// not get through (a response left unread by a navigation is ERR_ABORTED:
// not a failure of the address).
function watch(page, failures, origin) {
  page.on('pageerror', (e) => failures.push(e.message));
  page.on('requestfailed', (r) => {
    if (r.url().startsWith(origin) && r.failure()?.errorText !== 'net::ERR_ABORTED') {
      failures.push(`failed ${r.url()}: ${r.failure()?.errorText}`);
    }
  });
  page.on('response', (r) => {
    const sign_in_page = r.status() === 401 && new URL(r.url()).pathname === `${prefix}researcher/`;
    if (r.status() >= 400 && !sign_in_page) failures.push(`${r.status()} ${r.url()}`);
  });
}

test('participant pages, training and the dashboard work under a path prefix', async () => {
  const dir = freshDir('prefix');
  const db = join(dir, 'db.sqlite');
  execFileSync(clickerBinary, ['admin', 'add-user', 'alice', '--db', db], { input: `${password}\n` });
  const server = await startServer(dir, ['--study', prefixStudy(dir), '--path-prefix', prefix]);
  const proxy = await prefixProxy(new URL(server.url));
  const browser = await launchBrowser();
  const failures = [];
  try {
    const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
    // The completion page redirects to Prolific after 3 s: held until the page was read.
    let release;
    const released = new Promise((r) => { release = r; });
    await context.route('https://app.prolific.com/**', async (route) => {
      await released;
      return route.fulfill({ status: 200, contentType: 'text/html', body: '<p>prolific</p>' });
    });
    const page = await context.newPage();
    watch(page, failures, proxy.url);
    await page.goto(`${proxy.url}${prefix}?PROLIFIC_PID=prefix-pid&STUDY_ID=s1&SESSION_ID=x1`);
    await page.getByRole('button', { name: 'I agree' }).click();
    await page.waitForFunction(() => document.body.dataset.phase === 'instructions', null, { timeout: 10000 });
    const image = page.locator('#flow-root img');
    await image.waitFor();
    await page.waitForFunction(() => document.querySelector('#flow-root img')?.naturalWidth > 0, null, { timeout: 10000 });
    assert.equal(new URL(await image.evaluate((img) => img.src)).pathname, `${prefix}study/images/rooms.png`);
    await page.getByRole('button', { name: 'Continue' }).click();

    // The block runs over the WebSocket, through the proxy.
    await page.waitForFunction(() => Number(document.querySelector('canvas')?.dataset.step) >= 2, null, { timeout: 20000 });
    await page.getByRole('button', { name: 'Reward' }).click();
    await page.waitForFunction(() => document.body.dataset.acknowledged === '1', null, { timeout: 10000 });
    await page.getByRole('button', { name: 'Finish training' }).click({ timeout: 10000 });
    await page.getByRole('dialog').getByRole('button', { name: 'Yes, finish' }).click({ timeout: 10000 });
    await page.waitForFunction(() => document.body.dataset.phase === 'completion', null, { timeout: 20000 });
    assert.equal(await page.locator('#completion-code').textContent(), 'C1NFSDONE');

    const cookies = await context.cookies();
    assert.deepEqual(cookies.map((c) => [c.name, c.path]), [['clicker_participant', prefix]]);

    // The researcher's pages: sign-in (the guarded page's answer), the dashboard, its plots' library.
    const researcherContext = await browser.newContext({ viewport: { width: 1280, height: 900 } });
    const researcher = await researcherContext.newPage();
    watch(researcher, failures, proxy.url);
    await researcher.goto(`${proxy.url}${prefix}researcher/`);
    await researcher.getByLabel('Name').fill('alice');
    await researcher.getByLabel('Password').fill(password);
    await researcher.getByRole('button', { name: 'Sign in' }).click();
    // The dashboard's module imports uPlot (../vendor/): filled in, it loaded through the prefix.
    await researcher.waitForSelector('#study-select option[value="need-for-speed"]', { state: 'attached', timeout: 15000 });
    const researcherCookies = await researcherContext.cookies();
    assert.ok(researcherCookies.length >= 1);
    for (const c of researcherCookies) assert.equal(c.path, prefix, c.name);

    assert.deepEqual(failures, []);
    assert.deepEqual(proxy.outside, []);
    release();
    await page.waitForURL('https://app.prolific.com/**', { timeout: 10000 });
  } finally {
    await browser.close();
    await proxy.close();
    await server.stop();
  }
});
