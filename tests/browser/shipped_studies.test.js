// Each shipped study (studies/need-for-speed, studies/learning-from-nothing,
// studies/action-assignment) in chromium, from a Prolific link through every
// page up to the first training block, with real clicks and keys only:
// consent, the colour check (read from the plates' dots as a person would,
// plate_reader.js: the View holds no digit), surveys filled with a valid answer per item (attention
// checks as their wording asks), instructions, the tutorial, verification
// (oracle feedback: Reward for moves that bring the dog closer to the blue
// room, Punish for the others), the practice phases (a breadth-first
// solver over the Sokoban board the practice API sends), and then the first
// training block: a few steps and one press. The rows are read back
// through `clicker export`. The study is not finished.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { join, resolve } from 'node:path';
import { randomUUID } from 'node:crypto';
import { freshDir, startServer, launchBrowser, exportTable } from './harness.js';
import { readPlate } from './plate_reader.js';
import { recordPressSteps, stepAtPress } from './trainer_helpers.js';

const source = process.env.CLICKER_SOURCE_DIR ?? '.';
const studyPath = (name) => resolve(join(source, 'studies', name));

const flowView = async (page) => (await page.request.get(new URL('/api/flow', page.url()).href)).json();
const css = (id) => `#${id.replace(/[^A-Za-z0-9_-]/g, '_')}`;

// Waits until the page shows a phase other than `key` (index:type).
async function nextPhase(page, before, timeout = 20000) {
  await page.waitForFunction((k) => {
    const b = document.body.dataset;
    return `${b.phaseIndex}:${b.phase}` !== k && document.querySelector('#phase-title');
  }, before, { timeout });
}
const phaseKey = (page) => page.evaluate(() => `${document.body.dataset.phaseIndex}:${document.body.dataset.phase}`);

async function consent(page) {
  await page.click('#consent-agree');
}

async function colourCheck(page, phase) {
  const params = phase.params;
  const byRgb = new Map(params.task_colours.map((c) => [c.rgb, c.value]));
  const questions = [
    ...params.plates.plates.map((p) => ({ id: p.id, choices: p.choices, right: readPlate(p) })),
    ...params.plates.swatches.map((s) => ({ id: s.id, choices: s.choices, right: byRgb.get(s.rgb) })),
  ];
  assert.ok(params.plates.plates.length >= 2, 'the colour check has plates');
  for (const q of questions) {
    const index = q.choices.indexOf(q.right);
    assert.ok(index >= 0, `${q.right} is a choice of ${q.id}`);
    await page.click(`label[for="${css(`cv-${q.id}`).slice(1)}-${index}"]`);
  }
  await page.click('#colour-submit');
}

// The answer each item asks for: attention checks as their wording says.
async function survey(page, phase) {
  for (const item of phase.params.items) {
    const base = css(`item-${item.id}`);
    if (item.type === 'number') {
      await page.click(`${base}-input`);
      await page.keyboard.type(String(Math.min(Math.max(30, item.min ?? 0), item.max ?? 30)));
    } else if (item.type === 'short_text' || item.type === 'long_text' || item.type === 'text') {
      await page.click(`${base}-input`);
      await page.keyboard.type('A test answer.');
    } else if (item.type === 'likert') {
      // The page is not sent which point an attention check expects: the
      // wording names it ('please select "Strongly disagree"'), so choose
      // the point with that label; other items take the middle point.
      const labels = await page.locator(`${base} .choice label`).allTextContents();
      assert.ok(labels.length >= 2, `${item.id} has points`);
      const said = /select "([^"]+)"/i.exec(item.label)?.[1];
      const index = said ? labels.indexOf(said) : Math.floor(labels.length / 2);
      assert.ok(index >= 0, `"${said}" is a point of ${item.id}: ${labels}`);
      await page.click(`label[for="${base.slice(1)}-${index}"]`);
    } else if (item.type === 'single' || item.type === 'multiple') {
      await page.click(`label[for="${base.slice(1)}-0"]`);
    } else {
      assert.fail(`unknown survey item type ${item.type}`);
    }
  }
  await page.click('#survey-submit');
}

// Next through the pages ("k / n"; empty for one page); Next on the last
// page submits, and the caller waits for the next phase. (Clicking again
// while that submit is in flight would wait on a disabled button.)
async function instructions(page) {
  for (let i = 0; i < 20; i += 1) {
    const [at, of] = (await page.locator('#page-counter').textContent()).split(' / ');
    await page.click('#instructions-next');
    if (!of || at === of) return;
  }
  assert.fail('the instructions have at most 20 pages');
}

const stepOnScreen = (page) => page.evaluate(() => Number(document.querySelector('#world')?.dataset.step ?? -1));
const waitForStep = (page, n, timeout = 30000) => page.waitForFunction(
  (k) => Number(document.querySelector('#world')?.dataset.step ?? -1) >= k, n, { timeout });

// Runs `press` and waits for the server's ack of a new event. (The page's
// body[data-acknowledged] counts per connection and keeps the last block's
// count until the new block's first ack, so the frames are read instead.)
async function pressAcked(page, frames, press) {
  const from = frames.length;
  await press();
  for (let t = 0; !frames.slice(from).some((f) => f.type === 'ack'); t += 1) {
    assert.ok(t < 250, 'the server acknowledged the press');
    await page.waitForTimeout(20);
  }
}

// Records the WebSocket frames the training page receives (the states the
// page draws), for the verification oracle.
function watchFrames(page) {
  const frames = [];
  page.on('websocket', (ws) => ws.on('framereceived', (f) => {
    try { frames.push(JSON.parse(f.payload)); } catch { /* binary or not JSON */ }
  }));
  return frames;
}

// Practice API answers, for the Sokoban solver.
function watchPractice(page) {
  const views = [];
  page.on('response', async (r) => {
    if (!/\/api\/practice(\/|$)/.test(new URL(r.url()).pathname)) return;
    try { views.push(await r.json()); } catch { /* not JSON */ }
  });
  return views;
}

async function tutorial(page, frames) {
  await waitForStep(page, 2);
  await pressAcked(page, frames, () => page.getByRole('button', { name: /^Reward/ }).click());
  await page.getByRole('button', { name: 'Finish training' }).click();
}

// Cleanup world: the number of moves from each open cell to the inside of
// the room of `colour` (room borders are walls except at doors).
function roomDistances(env, colour) {
  const inside = (r, x, y) => x >= r.left && x <= r.right && y >= r.bottom && y <= r.top;
  const border = (r, x, y) => inside(r, x, y) && (x === r.left || x === r.right || y === r.bottom || y === r.top);
  const open = (x, y) => x >= 0 && y >= 0 && x < env.width && y < env.height
    && (!env.rooms.some((r) => border(r, x, y)) || env.doors.some((d) => inside(d, x, y)));
  const room = env.rooms.find((r) => r.color === colour);
  assert.ok(room, `a ${colour} room`);
  const dist = new Map();
  const queue = [];
  for (let x = room.left + 1; x < room.right; x += 1) {
    for (let y = room.bottom + 1; y < room.top; y += 1) { dist.set(`${x},${y}`, 0); queue.push([x, y]); }
  }
  while (queue.length) {
    const [x, y] = queue.shift();
    for (const [dx, dy] of [[1, 0], [-1, 0], [0, 1], [0, -1]]) {
      const k = `${x + dx},${y + dy}`;
      if (!dist.has(k) && open(x + dx, y + dy)) { dist.set(k, dist.get(`${x},${y}`) + 1); queue.push([x + dx, y + dy]); }
    }
  }
  return (agent) => dist.get(`${agent.x},${agent.y}`) ?? Infinity;
}

// Verification ("Move to the blue room", goal within N steps): oracle
// feedback with real clicks, Reward for each move that brings the dog
// closer to the blue room, Punish for the others. Returns once the server
// ended the attempt, with the attempt's last state and step.
async function verification(page, phase, frames) {
  // This attempt's session: a welcome from a session without tutorial
  // prompts that no earlier attempt used.
  const opened = (frames.verificationSessions ??= new Set());
  const isNew = (f) => f.type === 'welcome' && !f.block?.tutorial_prompts?.length && !opened.has(f.session_id);
  await page.waitForFunction(() => document.querySelector('#world'), null, { timeout: 10000 });
  for (let t = 0; !frames.some(isNew); t += 1) {
    assert.ok(t < 500, 'the verification session said welcome');
    await page.waitForTimeout(20);
  }
  const from = frames.findIndex(isNew);
  opened.add(frames[from].session_id);
  const welcome = frames[from];
  assert.equal(welcome.block.command, 'Move to the blue room');
  const distance = roomDistances(welcome.environment, 'blue');
  let before = welcome.state.agent;
  let seen = from + 1;
  const presses = { reward: 0, punish: 0 };
  for (;;) {
    while (seen >= frames.length) await page.waitForTimeout(20);
    const f = frames[seen];
    seen += 1;
    if (f.type === 'ended') return { ...f, presses, reached: distance(before) === 0 };
    if (f.type !== 'step' || !f.state) continue;
    const after = f.state.agent;
    // Press while this step is on screen (the press names the step shown,
    // and counts for the window it arrives in). A step already followed by
    // another, or by the end, is judged no more: the oracle never lags.
    await waitForStep(page, f.index, 5000).catch(() => {});
    const overtaken = () => frames.slice(seen).some((x) => x.type === 'step' || x.type === 'ended');
    if (overtaken() || (await stepOnScreen(page)) !== f.index || overtaken()) {
      presses.steps = f.index;
      before = after;
      continue;
    }
    const closer = distance(after) < distance(before);
    const button = page.getByRole('button', { name: closer ? /^Reward/ : /^Punish/ });
    // The block may end (goal reached) between the step and the click.
    const clicked = await button.click({ timeout: 2000 }).then(() => true, () => false);
    if (clicked) presses[closer ? 'reward' : 'punish'] += 1;
    presses.steps = f.index;
    before = after;
  }
}

async function walk(page, { frames, practiceViews, log }) {
  for (let n = 0; n < 40; n += 1) {
    await page.waitForFunction(() => document.querySelector('#phase-title'), null, { timeout: 20000 });
    const view = await flowView(page);
    const phase = view.phase;
    log.push(`${phase.index}:${phase.type}:${phase.id ?? ''}`);
    await page.waitForFunction((k) => `${document.body.dataset.phaseIndex}:${document.body.dataset.phase}` === k,
      `${phase.index}:${phase.type}`, { timeout: 10000 }); // the page shows the View's phase
    const key = await phaseKey(page);
    switch (phase.type) {
      case 'consent': await consent(page); break;
      case 'colour_vision': await colourCheck(page, phase); break;
      case 'survey': await survey(page, phase); break;
      case 'instructions': await instructions(page); break;
      case 'tutorial': await tutorial(page, frames); break;
      case 'verification': {
        const end = await verification(page, phase, frames);
        log.push(`verification ended: ${JSON.stringify(end)}`);
        // Passed: the next phase. Not passed: the same phase, next attempt.
        for (let t = 0; ; t += 1) {
          assert.ok(t < 100, 'the flow moves on after the verification attempt');
          const now = (await flowView(page)).phase;
          if (now.index !== phase.index || (now.attempt ?? 0) !== (phase.attempt ?? 0)) break;
          await page.waitForTimeout(100);
        }
        continue;
      }
      case 'practice_control': case 'practice_feedback': log.push(`keys ${(await practice(page, phase, practiceViews)).length}`); break;
      case 'training': return phase;
      default: assert.fail(`unexpected phase ${phase.type} (${log.join(' ')})`);
    }
    await nextPhase(page, key);
  }
  assert.fail(`no training phase reached: ${log.join(' ')}`);
}

// Sokoban over the board the practice API sends ({width, height, walls,
// goal}): the moves as learner/sokoban/world.cpp makes them, and each
// state's number of moves to a win (Infinity: the game is lost).
const MOVES = { north: [0, -1, 'ArrowUp'], south: [0, 1, 'ArrowDown'], east: [1, 0, 'ArrowRight'], west: [-1, 0, 'ArrowLeft'] };
function sokoban(env) {
  const wall = new Set(env.walls.map((c) => `${c.x},${c.y}`));
  const isWall = (x, y) => x < 0 || y < 0 || x >= env.width || y >= env.height || wall.has(`${x},${y}`);
  const key = (st) => `${st.agent.x},${st.agent.y},${st.box.x},${st.box.y}`;
  const won = (st) => st.box.x === env.goal.x && st.box.y === env.goal.y;
  const move = (st, m) => {
    const [dx, dy] = MOVES[m];
    const to = { x: st.agent.x + dx, y: st.agent.y + dy };
    if (to.x === st.box.x && to.y === st.box.y) {
      const beyond = { x: to.x + dx, y: to.y + dy };
      return isWall(beyond.x, beyond.y) ? st : { agent: to, box: beyond };
    }
    return isWall(to.x, to.y) ? st : { agent: to, box: st.box };
  };
  // Shortest path (a list of moves) from `st` to a state where `goal` holds.
  const path = (st, goal) => {
    const back = new Map([[key(st), null]]);
    const queue = [st];
    while (queue.length) {
      const cur = queue.shift();
      if (goal(cur)) {
        const moves = [];
        for (let k = key(cur); back.get(k); k = back.get(k).from) moves.unshift(back.get(k).m);
        return moves;
      }
      if (won(cur) && cur !== st) continue;
      for (const m of Object.keys(MOVES)) {
        const next = move(cur, m);
        if (!back.has(key(next))) { back.set(key(next), { from: key(cur), m }); queue.push(next); }
      }
    }
    return null;
  };
  const distance = (st) => path(st, won)?.length ?? Infinity;
  const lost = (st) => !won(st) && distance(st) === Infinity;
  const optimal = (st, m) => distance(move(st, m)) === distance(st) - 1;
  return { path, won, lost, move, distance, optimal };
}

// The practice API's latest answer after `count` answers.
async function practiceAnswer(page, views, count, what = '') {
  for (let t = 0; views.length <= count; t += 1) {
    assert.ok(t < 250, `the practice API answered ${what} (${views.length} answers so far)`);
    await page.waitForTimeout(20);
  }
  return views[views.length - 1];
}

// practice_control: win and lose the games the block asks for, with the
// arrow keys. practice_feedback: answer every item right (SfRA: P for an
// optimal move, N otherwise; SfAA: the arrow of an optimal move).
async function practice(page, phase, views) {
  const log = [];
  let count = views.length;
  await page.click('.practice-start');
  let view = await practiceAnswer(page, views, count);
  count = views.length;
  const game = sokoban(view.environment);
  await page.waitForFunction(() => document.activeElement?.id === 'practice-area');
  for (let turn = 0; !view.ended; turn += 1) {
    assert.ok(turn < 200, `practice ${phase.type} ended: ${JSON.stringify(view).slice(0, 400)}`);
    let key;
    if (phase.type === 'practice_control') {
      const c = view.control;
      const target = c.wins < c.wins_needed ? game.won : game.lost;
      const moves = game.path(view.state, target);
      assert.ok(moves?.length, `a way to ${c.wins < c.wins_needed ? 'win' : 'lose'} from ${JSON.stringify(view.state)}`);
      key = MOVES[moves[0]][2];
    } else {
      await page.waitForFunction(() => document.querySelector('.practice-controls button:not([disabled])'));
      const item = view.feedback.item;
      if (view.feedback.method === 'sfra') {
        key = game.optimal(item.state, item.action) ? view.feedback.keys.reward : view.feedback.keys.punish;
      } else {
        const best = Object.keys(MOVES).find((m) => game.optimal(item.state, m));
        key = MOVES[best][2];
      }
    }
    await page.keyboard.press(key);
    view = await practiceAnswer(page, views, count, `${phase.type} turn ${turn} key ${key} ${JSON.stringify(view).slice(0, 600)}`);
    count = views.length;
    log.push(key);
    const result = view.last?.result;
    if (!view.ended && (result === 'win' || result === 'loss')) {
      // The page shows the ended game for a moment with the buttons off
      // (keys pressed then do not count); it marks the input's outcome as
      // shown once they are on again.
      await page.waitForFunction((q) => document.getElementById('practice-area')?.dataset.seq === String(q) &&
        document.querySelector('.practice-controls button:not([disabled])'), view.seq);
    }
  }
  if (phase.type === 'practice_control') {
    assert.deepEqual([view.control.wins >= view.control.wins_needed, view.control.losses >= view.control.losses_needed], [true, true]);
  } else {
    assert.ok(view.feedback.streak >= view.feedback.required_streak, JSON.stringify(view.feedback));
  }
  await page.getByRole('button', { name: 'Continue' }).click();
  return log;
}

// One participant in a fresh browser context, from the Prolific link to the
// press in the first training block; then the rows, through `clicker export`.
async function participant(browser, server, dir, known, firstTraining) {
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
  const phase = await walk(page, { frames, practiceViews, log });
  const press = await firstTraining(page, phase, frames);
  assert.deepEqual(errors, []);
  const pressSteps = await page.evaluate(() => window.pressSteps);
  await context.close();

  const participants = exportTable(server.db, dir, 'tables/participants').filter((x) => !known.has(x.participant_id));
  assert.equal(participants.length, 1, 'one new participant');
  const me = participants[0].participant_id;
  known.add(me);
  assert.equal(participants[0].status, 'active');
  assert.equal(Number(participants[0].current_phase), phase.index);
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
  return { log, me, phase, press, checks: checks.length, cell: participants[0].cell_label ?? participants[0].condition };
}

async function runStudy(name, count = 1) {
  const dir = freshDir(`shipped-${name}`);
  const server = await startServer(dir, ['--study', studyPath(name)]);
  const browser = await launchBrowser();
  try {
    const known = new Set();
    const runs = [];
    for (let i = 0; i < count; i += 1) runs.push(await participant(browser, server, dir, known, firstPress));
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
  let press;
  if (phase.params.block.input === 'action') {
    await page.locator('#trainer').focus();
    await pressAcked(page, frames, () => page.keyboard.press('ArrowUp'));
    press = { table: 'tables/training_suggestions', step, row: { input: 'key', action: 'north' } };
  } else {
    await pressAcked(page, frames, () => page.getByRole('button', { name: /^(Reward|Positive reward)/ }).click());
    press = { table: 'tables/training_feedback', step, row: { value: '1', input: 'button' } };
  }
  await waitForStep(page, step + 2); // and the block runs on
  return press;
}

test('learning-from-nothing: consent, background survey, tutorial pages, first training block (Chase)', async () => {
  const [r] = await runStudy('learning-from-nothing');
  assert.deepEqual(r.log.map((x) => x.split(':')[1]), ['consent', 'survey', 'instructions', 'instructions', 'training']);
  assert.equal(r.checks, 1, 'the background survey has one attention check');
  assert.equal(r.phase.params.block.domain, 'chase');
});

test('need-for-speed: consent, colour check, survey, tutorial, verification, first training block (Cleanup)', async () => {
  const [r] = await runStudy('need-for-speed');
  const passed = r.log.filter((x) => x.startsWith('verification ended'));
  assert.equal(passed.length >= 1 && passed.at(-1).includes('"passed":true'), true, r.log.join('\n'));
  assert.ok(r.log.includes('1:colour_vision:colour_vision'), r.log.join('\n'));
  assert.equal(r.phase.params.block.domain, 'cleanup');
});

test('action-assignment: consent, instructions, both practice phases, first training block (SfRA and SfAA)', async () => {
  // Two participants: the balanced design gives the second the other order,
  // so both kinds of first block (reward buttons, arrow keys) are pressed.
  const runs = await runStudy('action-assignment', 2);
  for (const r of runs) {
    assert.deepEqual(r.log.filter((x) => /^\d/.test(x)).map((x) => x.split(':')[1]),
      ['consent', 'instructions', 'practice_control', 'practice_feedback', 'instructions', 'training'], r.log.join('\n'));
  }
  assert.deepEqual(runs.map((r) => r.phase.params.block.input).sort(), ['action', 'feedback'], runs.map((r) => r.cell).join(', '));
});
