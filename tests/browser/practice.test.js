// Practice phases in a real browser, keyboard only: chromium passes
// practice_control with the arrow keys, then practice_feedback by reward
// assignment (P/N) and by action assignment (arrows), on the real index page
// with runPracticePhase imported into it and called directly, so each phase's
// result is checked on its own (browser_shipped_studies goes through the shell).
// The map is the tiny one of tests/unit/server/practice/tiny_map.hpp, so
// every right answer is known by hand; the test reads the state the server
// holds through GET /api/practice and presses keys, never calls the input
// routes itself. The rows are checked in SQLite. Issue 15: a won game stays
// on the board (named by what it shows) for a moment; the agent's move is
// said as it happened (moved, pushed the box, or stopped by a wall); keys
// pressed while a verdict shows say that input is paused; the answer
// buttons are named by their words, the key in aria-keyshortcuts.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { join } from 'node:path';
import { freshDir, startServer, launchBrowser } from './harness.js';

const studyDir = join(process.env.CLICKER_SOURCE_DIR, 'tests/browser/studies/practice-keys');

// By hand, for the box on its start cell (2,1) of the tiny map: the moves
// from each agent cell that win, and the ones that push the box into the corner.
const WIN = {
  '1,1': ['east'], '1,2': ['north', 'east'], '2,2': ['west', 'north', 'east'],
  '3,2': ['west', 'west', 'north', 'east'], '3,1': ['south', 'west', 'west', 'north', 'east'],
};
const LOSE = {
  '3,1': ['west'], '3,2': ['north', 'west'], '2,2': ['east', 'north', 'west'],
  '1,2': ['east', 'east', 'north', 'west'], '1,1': ['south', 'east', 'east', 'north', 'west'],
};
const KEY = { north: 'ArrowUp', south: 'ArrowDown', east: 'ArrowRight', west: 'ArrowLeft' };
const cellOf = (state) => `${state.agent.x},${state.agent.y}`;

function sql(db, query) {
  return execFileSync('sqlite3', [db, query], { encoding: 'utf8' }).trim();
}

async function practiceView(page, url) {
  const response = await page.request.get(`${url}/api/practice`);
  assert.equal(response.status(), 200, await response.text());
  return response.json();
}

// Imports the module into the page and runs the current phase in a new root.
async function runPhase(page, url) {
  const flow = await (await page.request.get(`${url}/api/flow`)).json();
  await page.evaluate(async (phase) => {
    const { runPracticePhase } = await import('/js/practice/practice_phase.js');
    const root = document.createElement('div');
    root.id = `practice-root-${phase.index}`;
    document.querySelector('main').replaceChildren(root);
    delete document.body.dataset.practiceResult;
    runPracticePhase(root, phase).then(
      (result) => { document.body.dataset.practiceResult = JSON.stringify(result); },
      (error) => { document.body.dataset.practiceResult = `error: ${error.message}`; },
    );
  }, flow.phase);
  return flow.phase;
}

async function waitFor(page, fn, arg) {
  await page.waitForFunction(fn, arg, { timeout: 15000 });
}

test('keyboard only: practice_control with arrows, practice_feedback with P/N and with arrows', async () => {
  const dir = freshDir('practice');
  const server = await startServer(dir, ['--study', studyDir]);
  const browser = await launchBrowser();
  let stopped = false;
  try {
    const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
    const page = await context.newPage();
    // The index page first: its shell starts a participant and shows consent.
    // Wait for that, so the POST below resumes the shell's participant rather
    // than racing it for the cookie (CI once saw the shell's answer land last).
    await page.goto(`${server.url}/`);
    await waitFor(page, () => document.body.dataset.phase === 'consent');
    const start = await page.request.post(`${server.url}/api/participants`, { data: { query: '' } });
    assert.equal(start.status(), 200, await start.text());
    assert.equal((await page.request.post(`${server.url}/api/phases/0`, { data: { agree: true } })).status(), 200);

    // --- practice_control: win twice, lose once.
    const control = await runPhase(page, server.url);
    assert.equal(control.type, 'practice_control');
    await page.getByRole('heading', { name: 'Practice Phase' }).first().waitFor();
    assert.equal(await page.evaluate(() => document.activeElement.textContent), 'Start');
    await page.keyboard.press('Enter');
    await waitFor(page, () => document.activeElement?.id === 'practice-area');
    assert.match(await page.locator('#practice-progress').textContent(), /Games won: 0 of 2 · Games lost: 0 of 1/);
    let seq = -1;
    let moves = 0;
    for (const goal of ['win', 'lose', 'win']) {
      const view = await practiceView(page, server.url);
      const path = (goal === 'lose' ? LOSE : WIN)[cellOf(view.state)];
      for (const move of path) {
        seq += 1;
        moves += 1;
        await page.keyboard.press(KEY[move]);
        if (goal === 'win' && move === path.at(-1)) {
          // The won board stays (the box on the goal) before the next game or the end.
          const board = page.getByRole('img', { name: /The box is on the goal/ });
          await board.waitFor();
          await page.getByText('You won this game!', { exact: false }).waitFor();
          await page.waitForTimeout(1000);
          assert.equal(await board.count(), 1, 'the won board is still shown a second later');
        }
        if (goal === 'win' && view.control.wins === 1 && move === path.at(-1)) break; // the last move ends the phase
        await waitFor(page, (s) => document.getElementById('practice-area')?.dataset.seq === String(s), seq);
      }
      if (goal === 'lose') {
        assert.match(await page.locator('#practice-status').textContent(), /this game is lost/);
        assert.match(await page.locator('#practice-progress').textContent(), /Games won: 1 of 2 · Games lost: 1 of 1/);
      }
    }
    // The pass page, from the study's text, with Continue focused.
    await page.getByRole('heading', { name: 'Practice complete' }).waitFor();
    assert.equal(await page.evaluate(() => document.activeElement.textContent), 'Go on');
    await page.keyboard.press('Enter');
    await waitFor(page, () => document.body.dataset.practiceResult !== undefined);
    assert.deepEqual(JSON.parse(await page.evaluate(() => document.body.dataset.practiceResult)),
      { stop_reason: 'passed', passed: true });

    // --- practice_feedback, SfRA: one mistake on purpose, then three right.
    const sfra = await runPhase(page, server.url);
    assert.equal(sfra.type, 'practice_feedback');
    await page.keyboard.press('Enter');
    await page.getByRole('button', { name: 'Positive', exact: true }).waitFor();
    assert.equal(await page.getByRole('button', { name: 'Positive', exact: true }).getAttribute('aria-keyshortcuts'), 'P');
    assert.equal(await page.getByRole('button', { name: 'Negative', exact: true }).getAttribute('aria-keyshortcuts'), 'N');
    const WORD = { north: 'up', south: 'down', east: 'right', west: 'left' };
    const results = new Set();
    let answers = 0;
    for (;;) {
      await waitFor(page, (n) => document.getElementById('practice-area')?.dataset.item === String(n), answers);
      const { feedback } = await practiceView(page, server.url);
      // What the move did, as it happened.
      const said = await page.locator('#practice-prompt').textContent();
      const word = WORD[feedback.item.action];
      const expected = { moved: `The agent moved ${word}.`, pushed: `The agent moved ${word} and pushed the box.`,
        blocked: `The agent tried to move ${word}, but the way is blocked: it stayed where it was.` }[feedback.item.result];
      assert.ok(said.startsWith(expected), `${feedback.item.result}: "${said}"`);
      results.add(feedback.item.result);
      const optimal = WIN[cellOf(feedback.item.state)][0] === feedback.item.action;
      const mistake = answers === 1;
      await page.keyboard.press((optimal !== mistake) ? 'p' : 'n');
      if (answers === 0) {
        // A key while the verdict shows: not counted, and the page says input is paused.
        await page.keyboard.press('p');
        await page.getByText('Keys are paused until the next move is shown.').waitFor();
      }
      answers += 1;
      if (mistake) {
        await page.locator('#practice-retry').getByText('the count starts again').waitFor();
        assert.match(await page.locator('#practice-status').textContent(), /Not correct\./);
      }
      if (answers === 2 + 3) break;
    }
    // The fixture's sequence (sequence_seed 3) has each kind among the items answered.
    assert.deepEqual([...results].sort(), ['blocked', 'moved', 'pushed'], `the items' moves: ${[...results]}`);
    await page.getByRole('heading', { name: 'Practice complete' }).waitFor();
    await page.keyboard.press('Enter');
    await waitFor(page, () => document.body.dataset.practiceResult !== undefined);

    // --- practice_feedback, SfAA: the right arrow three times.
    const sfaa = await runPhase(page, server.url);
    assert.equal(sfaa.index, 3);
    await page.keyboard.press('Enter');
    for (let n = 0; n < 3; n += 1) {
      await waitFor(page, (i) => document.getElementById('practice-area')?.dataset.item === String(i), n);
      const { feedback } = await practiceView(page, server.url);
      await page.keyboard.press(KEY[WIN[cellOf(feedback.item.state)][0]]);
    }
    await page.getByRole('heading', { name: 'Practice complete' }).waitFor();
    await page.keyboard.press('Enter');
    await waitFor(page, () => document.body.dataset.practiceResult !== undefined);
    const flow = await (await page.request.get(`${server.url}/api/flow`)).json();
    assert.equal(flow.phase.type, 'completion');

    await server.stop();
    stopped = true;
    assert.equal(sql(server.db, 'SELECT COUNT(*) FROM practice_moves'), String(moves));
    assert.equal(sql(server.db, "SELECT COUNT(*) FROM practice_moves WHERE input = 'key'"), String(moves));
    assert.equal(sql(server.db, "SELECT group_concat(result) FROM (SELECT result FROM practice_moves WHERE result IN ('win', 'loss') ORDER BY client_seq)"), 'win,loss,win');
    assert.equal(sql(server.db, "SELECT COUNT(*) || ',' || SUM(correct) FROM practice_answers WHERE method = 'sfra'"), '5,4');
    assert.equal(sql(server.db, "SELECT COUNT(*) || ',' || SUM(correct) FROM practice_answers WHERE method = 'sfaa'"), '3,3');
    assert.equal(sql(server.db, "SELECT COUNT(*) FROM phase_results WHERE phase_type LIKE 'practice_%' AND json_extract(result, '$.passed') = 1"), '3');
  } finally {
    await browser.close();
    if (!stopped) await server.stop();
  }
});
