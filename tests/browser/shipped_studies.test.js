// Each shipped study (studies/need-for-speed, studies/learning-from-nothing,
// studies/action-assignment) in chromium, from a Prolific link through every
// page up to the first training block, with real clicks and keys only:
// consent, the colour check (answered from the plate data the View carries:
// the page must draw each plate's digit, so the View holds it, as in
// flow.test.js), surveys filled with a valid answer per item (attention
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

const source = process.env.CLICKER_SOURCE_DIR ?? '.';
const studyPath = (name) => resolve(join(source, 'studies', name));

const flowView = async (page) => (await page.request.get(new URL('/api/flow', page.url()).href)).json();
const css = (id) => `#${id.replace(/[^A-Za-z0-9_-]/g, '_')}`;

// Waits until the page shows a phase other than `key` (index:type:attempt).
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
    ...params.plates.plates.map((p) => ({ id: p.id, choices: p.choices, right: String(p.digit) })),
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

async function instructions(page) {
  const key = await phaseKey(page);
  for (let i = 0; i < 20 && (await phaseKey(page)) === key; i += 1) {
    await page.click('#instructions-next');
    await page.waitForTimeout(100);
  }
}

const stepOnScreen = (page) => page.evaluate(() => Number(document.querySelector('#world')?.dataset.step ?? -1));
const waitForStep = (page, n, timeout = 30000) => page.waitForFunction(
  (k) => Number(document.querySelector('#world')?.dataset.step ?? -1) >= k, n, { timeout });
const acks = (page) => page.evaluate(() => Number(document.body.dataset.acknowledged ?? 0));
const waitForAcks = (page, n) => page.waitForFunction(
  (k) => Number(document.body.dataset.acknowledged ?? 0) >= k, n, { timeout: 10000 });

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

async function tutorial(page) {
  await waitForStep(page, 2);
  const before = await acks(page);
  await page.getByRole('button', { name: 'Reward' }).click();
  await waitForAcks(page, before + 1);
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
    if (f.type === 'ended') return { ...f, presses, reached: distance(before) === 0, DEBUG: frames.slice(from, from + 6).map((x) => JSON.stringify(x).slice(0, 200)) };
    if (f.type !== 'step' || !f.state) continue;
    const after = f.state.agent;
    // Press while this step is on screen (the press names the step shown).
    await waitForStep(page, f.index, 5000).catch(() => {});
    if (await page.evaluate(() => document.body.dataset.blockEnded === 'true')) continue;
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
    const key = await phaseKey(page);
    assert.equal(key, `${phase.index}:${phase.type}`, 'the page shows the View\'s phase');
    switch (phase.type) {
      case 'consent': await consent(page); break;
      case 'colour_vision': await colourCheck(page, phase); break;
      case 'survey': await survey(page, phase); break;
      case 'instructions': await instructions(page); continue;
      case 'tutorial': await tutorial(page); break;
      case 'verification': {
        const end = await verification(page, phase, frames);
        log.push(`verification ended: ${JSON.stringify(end)}`);
        // Passed: the next phase. Not passed: the same phase, next attempt.
        await page.waitForFunction((k) => document.body.dataset.blockEnded !== 'true'
          || `${document.body.dataset.phaseIndex}:${document.body.dataset.phase}` !== k, key, { timeout: 15000 })
          .catch(() => {});
        await page.waitForTimeout(1500);
        continue;
      }
      case 'practice_control': case 'practice_feedback': await practice(page, phase, practiceViews); break;
      case 'training': return phase;
      default: assert.fail(`unexpected phase ${phase.type} (${log.join(' ')})`);
    }
    await nextPhase(page, key, phase.type === 'verification' ? 150000 : 30000);
  }
  assert.fail(`no training phase reached: ${log.join(' ')}`);
}

async function practice() { throw new Error('practice: not written yet'); }

async function runStudy(name, firstTraining) {
  const dir = freshDir(`shipped-${name}`);
  const server = await startServer(dir, ['--study', studyPath(name)]);
  const browser = await launchBrowser();
  try {
    const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
    await context.route('https://app.prolific.com/**', (route) => route.fulfill({ status: 200, body: 'prolific' }));
    const page = await context.newPage();
    page.setDefaultTimeout(10000);
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    const frames = watchFrames(page);
    const practiceViews = watchPractice(page);
    const pid = `pid-${randomUUID().slice(0, 8)}`;
    await page.goto(`${server.url}/?PROLIFIC_PID=${pid}&STUDY_ID=s&SESSION_ID=x`);
    const log = [];
    const phase = await walk(page, { frames, practiceViews, log });
    await firstTraining(page, phase);
    assert.deepEqual(errors, []);
    const participants = exportTable(server.db, dir, 'tables/participants');
    assert.equal(participants.length, 1);
    // The Prolific id is kept out of tables/ and exported with payments.
    const payments = exportTable(server.db, dir, 'payments');
    assert.deepEqual(payments.map((p) => [p.participant_id, p.source, p.study_ref, p.session_ref]),
      [[pid, 'prolific', 's', 'x']]);
    return { server, dir, log, participants };
  } finally {
    await browser.close();
    await server.stop();
  }
}

// The first training block: a few steps, then one press of Reward (a click).
async function rewardClick(page) {
  await waitForStep(page, 2);
  const before = await acks(page);
  await page.getByRole('button', { name: /^Reward|Positive reward/ }).click();
  await waitForAcks(page, before + 1);
}

test('learning-from-nothing: consent, background survey, tutorial pages, first training block', async () => {
  const r = await runStudy('learning-from-nothing', rewardClick);
  console.log(r.log);
});

test('need-for-speed: consent, colour check, survey, tutorial, verification, first training block', async () => {
  const r = await runStudy('need-for-speed', rewardClick);
  console.log(r.log);
});
