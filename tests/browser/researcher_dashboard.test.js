// The researcher's dashboard in a real browser: a researcher added with
// `clicker admin add-user` (password on stdin) signs in, opens the
// dashboard, and watches a participant train in a second browser page (the
// real participant page, on a small copy of need-for-speed whose only
// training block is a short Cleanup block at a fixed fast speed): the live
// row appears and its steps grow, blocks.csv downloads through an export
// job, and Figure 4 draws its points (pixels of the first series' colour on
// the canvas; an empty plot has none); then the participant list withdraws
// the participant, whose page stops with the withdrawal's message, and a
// preview of a cell opens the participant pages flagged as a preview.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { cpSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { freshDir, startServer, launchBrowser, clickerBinary, parseCsv } from './harness.js';

const password = 'a long enough password';

function smallStudy(dir) {
  const folder = join(dir, 'study');
  cpSync(join(process.env.CLICKER_SOURCE_DIR, 'tests', 'fixtures', 'one-block-study'), folder, { recursive: true });
  const study = JSON.parse(readFileSync(join(folder, 'study.json'), 'utf8'));
  study.name = 'dashboard-test';
  const training = study.phases.find((p) => p.type === 'training');
  training.block.speed = { model: 'fixed', interval_ms: 400 };
  training.block.stop = { finish_button: true, max_steps: 400 };
  study.phases = [study.phases.find((p) => p.type === 'consent'), training,
    study.phases.find((p) => p.type === 'completion')];
  writeFileSync(join(folder, 'study.json'), JSON.stringify(study, null, 1));
  return folder;
}

// Pixels of the canvas whose colour is within a small distance of rgb.
function countColour(page, selector, [r, g, b]) {
  return page.evaluate(({ selector, r, g, b }) => {
    const canvas = document.querySelector(selector);
    const data = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
    let n = 0;
    for (let i = 0; i < data.length; i += 4) {
      if (data[i + 3] > 200 && Math.abs(data[i] - r) + Math.abs(data[i + 1] - g) + Math.abs(data[i + 2] - b) < 40) n += 1;
    }
    return n;
  }, { selector, r, g, b });
}

test('a signed-in researcher sees a participant train live, downloads blocks.csv and sees Figure 4', async () => {
  const dir = freshDir('dashboard');
  const db = join(dir, 'db.sqlite');
  execFileSync(clickerBinary, ['admin', 'add-user', 'alice', '--db', db], { input: `${password}\n` });
  const server = await startServer(dir, ['--study', smallStudy(dir)]);
  const browser = await launchBrowser();
  try {
    const researcher = await (await browser.newContext({ viewport: { width: 1280, height: 900 }, acceptDownloads: true })).newPage();
    const errors = [];
    researcher.on('pageerror', (e) => errors.push(e.message));
    // Every failed request but the guarded page's own 401 before sign-in.
    researcher.on('response', (r) => {
      if (r.status() >= 400 && !(r.status() === 401 && r.url() === `${server.url}/researcher/`)) {
        errors.push(`${r.status()} ${r.url()}`);
      }
    });
    // The guarded page answers with the sign-in form; signing in opens the dashboard.
    await researcher.goto(`${server.url}/researcher/`);
    await researcher.getByLabel('Name').fill('alice');
    await researcher.getByLabel('Password').fill(password);
    await researcher.getByRole('button', { name: 'Sign in' }).click();
    await researcher.waitForSelector('#study-select option[value="dashboard-test"]', { state: 'attached', timeout: 15000 });
    assert.equal(await researcher.locator('#live tbody tr').count(), 0);

    // The participant, in a second browser context (its own cookies).
    const participant = await (await browser.newContext({ viewport: { width: 1280, height: 720 } })).newPage();
    const start = await participant.request.post(`${server.url}/api/participants`, { data: { query: '' } });
    assert.equal(start.status(), 200, await start.text());
    const consent = await participant.request.post(`${server.url}/api/phases/0`, { data: { agree: true } });
    assert.equal(consent.status(), 200, await consent.text());
    assert.equal((await consent.json()).view.phase.type, 'training');
    await participant.goto(`${server.url}/`);
    await participant.waitForFunction(() => Number(document.querySelector('canvas')?.dataset.step) >= 2, null,
                                      { timeout: 20000 });
    for (let i = 0; i < 3; i += 1) {
      await participant.getByRole('button', { name: 'Reward' }).click();
      await participant.waitForFunction((n) => Number(document.body.dataset.acknowledged) >= n, i + 1, { timeout: 10000 });
      await participant.waitForTimeout(450); // the next step, so each press gets its own window
    }

    // The live row: condition, the training block, steps that grow between polls.
    const liveSteps = () => researcher.evaluate(() => {
      const row = document.querySelector('#live tbody tr');
      return row ? Number(row.children[4].textContent) : -1;
    });
    await researcher.waitForFunction(() => Number(document.querySelector('#live tbody tr')?.children[4].textContent) >= 2,
                                     null, { timeout: 15000 });
    const firstSteps = await liveSteps();
    const row = await researcher.locator('#live tbody tr').first().innerText();
    assert.match(row, /speed=(fast|slow)/);
    assert.match(row, /training/);
    await researcher.waitForFunction((s) => Number(document.querySelector('#live tbody tr')?.children[4].textContent) > s,
                                     firstSteps, { timeout: 15000 });
    assert.ok(await liveSteps() > firstSteps);
    assert.equal(await researcher.locator('#states tbody tr td').nth(4).innerText(), '1'); // one training now

    // blocks.csv through an export job: header and the running block's row.
    const downloadEvent = researcher.waitForEvent('download', { timeout: 20000 });
    await researcher.getByRole('button', { name: 'blocks.csv' }).click();
    const download = await downloadEvent;
    assert.equal(download.suggestedFilename(), 'blocks.csv');
    const text = readFileSync(await download.path(), 'utf8');
    const header = text.slice(0, text.indexOf('\r\n')).split(',');
    for (const column of ['participant_id', 'study', 'condition', 'total_actions', 'explicit_feedback', 'strategy']) {
      assert.ok(header.includes(column), `blocks.csv has ${column}`);
    }
    const rows = parseCsv(text);
    assert.equal(rows.length, 1);
    assert.equal(rows[0].study, 'dashboard-test');
    assert.equal(rows[0].phase_type, 'training');
    assert.ok(Number(rows[0].total_actions) >= firstSteps);
    assert.ok(Number(rows[0].explicit_feedback) >= 1);
    await researcher.waitForFunction(() => /ready/.test(document.getElementById('download-status').textContent));

    // Figure 4d (explicit feedback) has a point above zero: its canvas holds the series colour.
    const figure = 'figure:nth-of-type(4) canvas';
    await researcher.waitForFunction((sel) => document.querySelectorAll('#plots figure').length >= 4 &&
      document.querySelector(`#plots ${sel}`), figure, { timeout: 15000 });
    const drawn = await countColour(researcher, `#plots section ${figure}`, [0x1f, 0x4e, 0x9e]);
    assert.ok(drawn > 20, `Figure 4d shows its point (${drawn} pixels of the series colour)`);
    // An empty figure has none of it: the same plot code on no data.
    const empty = await researcher.evaluate(async () => {
      const { figure } = await import('/researcher/plots.js');
      const f = figure({ title: 'empty', xLabel: 'x', yLabel: 'y', categories: ['a'], series: [{ label: 's', values: [null] }], kind: 'dots' });
      document.body.append(f.element);
      f.element.querySelector('canvas').id = 'empty-plot';
      return true;
    });
    assert.ok(empty);
    assert.equal(await countColour(researcher, '#empty-plot', [0x1f, 0x4e, 0x9e]), 0);

    // The other papers' sections, drawn from plot data in the server's format
    // (this study has none of their blocks): Loftin's Table I/III counts two
    // blocks of c1 (R+/P+ and R+/P-: 1 of 2 each, 50%; trainer error mean
    // (0.1 + 0.3) / 2 = 0.200), Table II one switch, Raza's Table 2 with 8
    // steps, 5 feedbacks (62.5% of steps), 3 correct (60.0%), 1 wrong (20.0%).
    const tables = await researcher.evaluate(async () => {
      const { paperSections } = await import('/researcher/paper_plots.js');
      const cols = ['phase_type', 'condition', 'strategy', 'trainer_error'].map((name) => ({ name, type: 'text', unit: '' }));
      const { elements } = paperSections({
        kinds: ['strategy', 'assignment'],
        blocks: { columns: cols, rows: [['training', 'c1', 'R+/P+', 0.1], ['training', 'c1', 'R+/P-', 0.3], ['tutorial', 'c1', 'R-/P-', 0.9]] },
        switches: [{ condition: 'c1', begin: 'R+/P+', end: 'R-/P-', blocks: 1 }],
        assignment: [{ condition: 'c1', method: 'q_sfra', steps: 8, feedback: 5, correct: 3, wrong: 1 }],
      });
      return elements.flatMap((e) => [...e.querySelectorAll('tr')].map((tr) => [...tr.children].map((c) => c.textContent)));
    });
    assert.deepEqual(tables, [
      ['condition', 'R+/P+', 'R+/P-', 'R-/P+', 'R-/P-', 'blocks', 'mean trainer error'],
      ['c1', '1 (50%)', '1 (50%)', '0 (0%)', '0 (0%)', '2', '0.200'],
      ['condition', 'first half', 'second half', 'blocks'],
      ['c1', 'R+/P+', 'R-/P-', '1'],
      ['', 'c1 · q_sfra'],
      ['total steps', '8'],
      ['total feedbacks', '5 (62.5%)'],
      ['correct feedbacks', '3 (60.0%)'],
      ['wrong feedbacks', '1 (20.0%)'],
    ]);

    // The participant list: the one participant, active, without a panel ID
    // (a direct link); withdrawing them (a reason, then the confirmation)
    // stops their page with the withdrawal's message and empties the list.
    await researcher.waitForFunction(() => document.querySelectorAll('#participants tbody tr').length === 1, null,
                                     { timeout: 15000 });
    const listed = await researcher.locator('#participants tbody tr').first().innerText();
    assert.match(listed, /active/);
    assert.match(listed, /speed=(fast|slow)/);
    await researcher.getByRole('button', { name: /^Withdraw participant / }).click();
    assert.ok(await researcher.locator('#withdraw-dialog').evaluate((d) => d.open));
    await researcher.getByLabel('Reason (kept, without any ID)').fill('asked by email');
    await researcher.getByRole('button', { name: 'Withdraw and delete their data' }).click();
    await researcher.waitForFunction(() => /withdrawn: \d+ rows deleted/.test(document.getElementById('withdraw-status').textContent),
                                     null, { timeout: 15000 });
    await participant.waitForFunction(() => /You have withdrawn from this study/.test(document.body.innerText), null,
                                      { timeout: 15000 });
    await researcher.waitForFunction(() => /^0 participant/.test(document.getElementById('participants-status').textContent),
                                     null, { timeout: 15000 });
    assert.equal(await researcher.locator('#participants tbody tr').count(), 0);

    // A preview of the second cell: the link opens the participant pages in a
    // new tab, on the consent page, with the preview banner; the list marks it.
    await researcher.getByLabel('Preview a cell of the served study').selectOption('1');
    await researcher.getByRole('button', { name: 'Start a preview' }).click();
    const link = researcher.getByRole('link', { name: 'open the participant pages' });
    await link.waitFor({ timeout: 15000 });
    const [tab] = await Promise.all([researcher.context().waitForEvent('page'), link.click()]);
    await tab.waitForSelector('body[data-phase="consent"]', { timeout: 15000 });
    assert.ok(await tab.locator('#preview-banner').isVisible());
    await researcher.waitForFunction(() => /\(preview\)/.test(document.querySelector('#participants tbody')?.innerText ?? ''),
                                     null, { timeout: 15000 });
    assert.deepEqual(errors, []);
  } finally {
    await browser.close();
    await server.stop();
  }
});
