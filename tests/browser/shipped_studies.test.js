// Each shipped study (studies/need-for-speed, studies/learning-from-nothing,
// studies/action-assignment) in chromium, from a Prolific link through every
// page up to the first training block, with real clicks and keys only
// (study_walker.js), then the first training block: a few steps and one
// press. The rows are read back through `clicker export`. The study is not
// finished (learning-from-nothing goes on to its first strategy prompt).
//
// On every page (issue 15): one h1, headings that never skip a level and
// no heading said twice; what each study's pages say where they depart
// from the papers (below, per study); the colour plates' size and choices;
// "None of these" standing alone; the trainer's heading, labels, progress
// and Finish minimum.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { join, resolve } from 'node:path';
import { randomUUID } from 'node:crypto';
import { freshDir, startServer, launchBrowser, exportTable } from './harness.js';
import { recordPressSteps, stepAtPress } from './trainer_helpers.js';
import { pageRecord, pressAcked, stepOnScreen, waitForStep, walk, watchFrames, watchPractice } from './study_walker.js';

const source = process.env.CLICKER_SOURCE_DIR ?? '.';
const studyPath = (name) => resolve(join(source, 'studies', name));

// One participant in a fresh browser context, from the Prolific link to the
// press in the first training block; then the rows, through `clicker export`.
async function participant(browser, server, dir, known, firstTraining, after) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
  await context.route('https://app.prolific.com/**', (route) => route.fulfill({ status: 200, body: 'prolific' }));
  const page = await context.newPage();
  await recordPressSteps(page);
  page.setDefaultTimeout(10000);
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  const frames = watchFrames(page);
  const practiceViews = watchPractice(page);
  const pid = `pid-${randomUUID().slice(0, 8)}`;
  await page.goto(`${server.url}/?PROLIFIC_PID=${pid}&STUDY_ID=s&SESSION_ID=x`);
  const log = [];
  const pages = [];
  const phase = await walk(page, { frames, practiceViews, log, pages });
  const press = await firstTraining(page, phase, frames);
  pages.push(await pageRecord(page));
  const current = after ? await after(page, phase, pages) : phase.index;
  assert.deepEqual(errors, []);
  const pressSteps = await page.evaluate(() => window.pressSteps);
  await context.close();

  const participants = exportTable(server.db, dir, 'tables/participants').filter((x) => !known.has(x.participant_id));
  assert.equal(participants.length, 1, 'one new participant');
  const me = participants[0].participant_id;
  known.add(me);
  assert.equal(participants[0].status, 'active');
  assert.equal(Number(participants[0].current_phase), current);
  // The Prolific id is kept out of tables/ and exported with payments.
  const payments = exportTable(server.db, dir, 'payments').filter((x) => x.participant_id === pid);
  assert.deepEqual(payments.map((x) => [x.source, x.study_ref, x.session_ref]), [['prolific', 's', 'x']]);
  const consents = exportTable(server.db, dir, 'tables/consents').filter((c) => c.participant_id === me);
  assert.deepEqual(consents.map((c) => c.agreed), ['1']);
  // Every attention check was answered as its wording asks.
  const checks = exportTable(server.db, dir, 'tables/survey_responses')
    .filter((r) => r.participant_id === me && r.attention_check === '1');
  for (const c of checks) assert.equal(c.attention_pass, '1', JSON.stringify(c));
  // The training block: its session, a few steps, and the press.
  const sessions = exportTable(server.db, dir, 'tables/training_sessions')
    .filter((x) => x.participant_id === me && x.phase_type === 'training' && Number(x.phase_index) === phase.index);
  assert.equal(sessions.length, 1, 'one session for the first training block');
  const steps = exportTable(server.db, dir, 'tables/training_steps').filter((x) => x.session_id === sessions[0].session_id);
  assert.ok(steps.length >= 3, `${steps.length} steps`);
  const rows = exportTable(server.db, dir, press.table).filter((x) => x.session_id === sessions[0].session_id);
  assert.equal(rows.length, 1, `${press.table}: ${JSON.stringify(rows)}`);
  for (const [k, v] of Object.entries(press.row)) assert.equal(rows[0][k], v, `${press.table}.${k}: ${JSON.stringify(rows[0])}`);
  // It names the step on screen at the press (at least the one read before).
  assert.equal(Number(rows[0].shown_step), await stepAtPress(null, rows[0], pressSteps), JSON.stringify(rows[0]));
  assert.ok(Number(rows[0].shown_step) >= press.step, JSON.stringify(rows[0]));
  return { log, me, phase, press, pages, checks: checks.length, cell: participants[0].cell_label ?? participants[0].condition };
}

async function runStudy(name, count = 1, after = null) {
  const dir = freshDir(`shipped-${name}`);
  const server = await startServer(dir, ['--study', studyPath(name)]);
  const browser = await launchBrowser();
  try {
    const known = new Set();
    const runs = [];
    for (let i = 0; i < count; i += 1) runs.push(await participant(browser, server, dir, known, firstPress, after));
    return runs;
  } finally {
    await browser.close();
    await server.stop();
  }
}

// The first training block: a few steps, then one press: a click on
// Reward (feedback blocks) or the Up arrow key (action blocks).
async function firstPress(page, phase, frames) {
  await waitForStep(page, 2);
  const step = await stepOnScreen(page);
  const limit = phase.params.block.stop?.max_steps;
  if (limit) {
    // A block with a step limit shows how far it has come.
    const bar = page.getByRole('progressbar', { name: phase.params.block.labels?.progress ?? 'Progress through the training' });
    assert.equal(await bar.getAttribute('max'), String(limit));
    assert.ok(Number(await bar.evaluate((b) => b.value)) >= step, 'the bar follows the steps');
  }
  let press;
  if (phase.params.block.input === 'action') {
    await page.locator('#trainer').focus();
    await pressAcked(page, frames, () => page.keyboard.press('ArrowUp'));
    press = { table: 'tables/training_suggestions', step, row: { input: 'key', action: 'north' } };
  } else {
    // Named by their words alone (the key is a hint outside the name).
    const name = phase.params.block.labels?.reward ?? 'Reward';
    await pressAcked(page, frames, () => page.getByRole('button', { name, exact: true }).click());
    press = { table: 'tables/training_feedback', step, row: { value: '1', input: 'button' } };
  }
  await waitForStep(page, step + 2); // and the block runs on
  return press;
}

const pageOf = (r, id) => r.pages.find((p) => p.id === id);

// learning-from-nothing, after the first press: Finish before step 10 is
// refused with the reason, then, once available, confirmed; the strategy
// prompt that follows is worded for this study and its controls.
async function finishFirstSession(page, phase, pages) {
  const finish = page.getByRole('button', { name: 'Finish training', exact: true });
  if (await stepOnScreen(page) < 8) {
    await finish.focus();
    await page.keyboard.press('Enter');
    await page.getByText('You can finish training from step 10 on.').waitFor();
    assert.equal(await page.getByRole('dialog').count(), 0);
  }
  await page.locator('#trainer').focus();
  await page.waitForFunction(() => document.querySelector('#finish')?.getAttribute('aria-disabled') === 'false', null, { timeout: 40000 });
  await finish.click();
  await page.getByRole('dialog', { name: 'Finish training?' }).getByRole('button', { name: 'Yes, finish' }).click();
  await page.waitForFunction(() => document.body.dataset.phase === 'prompt' && document.querySelector('#phase-title'), null, { timeout: 20000 });
  pages.push({ ...(await pageRecord(page)), id: 'strategy' });
  return phase.index + 1;
}

test('learning-from-nothing: consent, background survey, tutorial pages, first training block (Chase), its strategy prompt', async () => {
  const [r] = await runStudy('learning-from-nothing', 1, finishFirstSession);
  assert.deepEqual(r.log.map((x) => x.split(':')[1]), ['consent', 'survey', 'instructions', 'instructions', 'training']);
  assert.equal(r.checks, 1, 'the background survey has one attention check');
  assert.equal(r.phase.params.block.domain, 'chase');
  assert.ok(!pageOf(r, 'background').text.includes('optional'), 'no "optional" note on a page without optional questions');
  const strategy = pageOf(r, 'strategy').text;
  assert.match(strategy, /when did you decide to finish training\?/, strategy);
  for (const gone of ['previous experiment', 'start over', 'change the task']) assert.ok(!strategy.includes(gone), strategy);
});

test('need-for-speed: consent, colour check, survey, tutorial, verification, first training block (Cleanup)', async () => {
  const [r] = await runStudy('need-for-speed');
  const passed = r.log.filter((x) => x.startsWith('verification ended'));
  assert.equal(passed.length >= 1 && passed.at(-1).includes('"passed":true'), true, r.log.join('\n'));
  assert.ok(r.log.includes('1:colour_vision:colour_vision'), r.log.join('\n'));
  assert.equal(r.phase.params.block.domain, 'cleanup');
  // The instructions say "written" commands and show the training screen.
  const how = r.pages.find((p) => p.title === 'How to train the dog');
  assert.ok(how && !how.text.includes('spoken') && how.text.includes('written commands'), how?.text);
  assert.deepEqual(how.images.map((i) => [i.alt.startsWith('The training screen.'), i.loaded]), [[true, true]]);
  assert.ok(!pageOf(r, 'background').text.includes('optional'), pageOf(r, 'background').text);
  // Before the very first command: no "Next command", no "Well done".
  const first = r.pages.filter((p) => p.type === 'instructions').at(-1);
  assert.equal(first.title, 'First command', JSON.stringify(first));
  assert.ok(!first.text.includes('Well done'), first.text);
  // The trainer: one heading, the command; where it is; Finish from step 10.
  const trainer = r.pages.at(-1);
  assert.equal(trainer.title, r.phase.params.block.environment);
  assert.match(trainer.text, /Command 1 of 6/);
  assert.match(trainer.text, /You can finish training from step 10 on\./);
});

test('action-assignment: consent, instructions, both practice phases, first training block (SfRA and SfAA)', async () => {
  // Two participants: the balanced design gives the second the other order,
  // so both kinds of first block (reward buttons, arrow keys) are pressed.
  const runs = await runStudy('action-assignment', 2);
  for (const r of runs) {
    assert.deepEqual(r.log.filter((x) => /^\d/.test(x)).map((x) => x.split(':')[1]),
      ['consent', 'instructions', 'practice_control', 'practice_feedback', 'instructions', 'training'], r.log.join('\n'));
    // Fig. 4's meaning in plain English; the training page names its real button and length.
    const instructions = r.pages.find((p) => p.title === 'Instructions').text;
    assert.match(instructions, /You tell the AI agent which action to take\./);
    assert.ok(!instructions.includes('tell right action'), instructions);
    const intro = r.pages.find((p) => p.title === 'Training Phase 1').text;
    assert.match(intro, /Select "Continue" when you are ready to begin\./);
    assert.match(intro, /The training lasts 200 steps/);
    assert.ok(!intro.includes('Press "Start"') && !intro.includes('at least 200'), intro);
    // 200 steps with an end in sight: "Step k of 200" and a progress bar.
    const trainer = r.pages.at(-1);
    assert.match(trainer.text, /Step \d+ of 200/);
  }
  assert.deepEqual(runs.map((r) => r.phase.params.block.input).sort(), ['action', 'feedback'], runs.map((r) => r.cell).join(', '));
});
