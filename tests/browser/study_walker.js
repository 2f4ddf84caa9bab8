// Walks a participant of a shipped study through its pages in chromium
// with real clicks and keys, as a Prolific participant would: consent, the
// colour check (read from the plates' dots as a person would,
// plate_reader.js: the View holds no digit), surveys filled with
// a valid answer per item (attention checks as their wording asks),
// instructions, the tutorial (the press each prompt asks for, then Finish),
// verification (oracle feedback: Reward for moves that bring the dog closer
// to the blue room, Punish for the others) and the practice phases (a
// breadth-first solver over the Sokoban board the practice API sends), up
// to the first training block. Used by shipped_studies.test.js and by
// screenshots.js (which goes on to the end). Each page's headings are
// checked on the way (page_checks.js) and its title, text and images kept.
import assert from 'node:assert/strict';
import { roomDistances } from './trainer_helpers.js';
import { assertHeadings } from './page_checks.js';
import { readPlate } from './plate_reader.js';

export const flowView = async (page) => (await page.request.get(new URL('/api/flow', page.url()).href)).json();
const css = (id) => `#${id.replace(/[^A-Za-z0-9_-]/g, '_')}`;

// Waits until the page shows a phase other than `key` (index:type).
export async function nextPhase(page, before, timeout = 20000) {
  await page.waitForFunction((k) => {
    const b = document.body.dataset;
    return `${b.phaseIndex}:${b.phase}` !== k && document.querySelector('#phase-title');
  }, before, { timeout });
}
export const phaseKey = (page) => page.evaluate(() => `${document.body.dataset.phaseIndex}:${document.body.dataset.phase}`);

export async function consent(page) {
  await page.click('#consent-agree');
}

export async function colourCheck(page, phase) {
  const params = phase.params;
  const byRgb = new Map(params.task_colours.map((c) => [c.rgb, c.value]));
  const questions = [
    ...params.plates.plates.map((p) => ({ id: p.id, choices: p.choices, right: readPlate(p) })),
    ...params.plates.swatches.map((s) => ({ id: s.id, choices: s.choices, right: byRgb.get(s.rgb) })),
  ];
  assert.ok(params.plates.plates.length >= 2, 'the colour check has plates');
  // Large plates, and "Nothing / can't tell" always the last answer.
  for (const box of await page.locator('canvas.plate').all()) {
    assert.ok((await box.boundingBox()).width >= 400, 'a plate is at least 400 px wide at 1280 px');
  }
  for (const q of questions) {
    const labels = await page.locator(`${css(`cv-${q.id}`)} .choice label`).allTextContents();
    assert.equal(labels.at(-1), params.nothing_label, `${q.id}: ${labels}`);
    const index = q.choices.indexOf(q.right);
    assert.ok(index >= 0, `${q.right} is a choice of ${q.id}`);
    await page.click(`label[for="${css(`cv-${q.id}`).slice(1)}-${index}"]`);
  }
  // The colour squares are named by their place, not by the colour asked for.
  const swatches = params.plates.swatches.length;
  await page.getByRole('img', { name: `Colour square 1 of ${swatches}` }).waitFor();
  await page.click('#colour-submit');
}

// The answer each item asks for: attention checks as their wording says.
export async function survey(page, phase) {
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
    } else if (item.type === 'multiple' && (item.options ?? []).some((o) => o.exclusive)) {
      // "None of these" stands alone: ticking it unticks the others, and the reverse.
      const none = item.options.findIndex((o) => o.exclusive);
      await page.click(`label[for="${base.slice(1)}-0"]`);
      await page.click(`label[for="${base.slice(1)}-${none}"]`);
      assert.equal(await page.isChecked(`${base}-0`), false, `${item.id}: the exclusive option unticked the first`);
      await page.click(`label[for="${base.slice(1)}-0"]`);
      assert.equal(await page.isChecked(`${base}-${none}`), false, `${item.id}: the first unticked the exclusive option`);
      if (item.other) assert.equal(await page.isVisible(`${base}-other-text`), false, 'no "Please describe" without Other');
    } else if (item.type === 'single' || item.type === 'multiple') {
      await page.click(`label[for="${base.slice(1)}-0"]`);
      if (item.other) assert.equal(await page.isVisible(`${base}-other-text`), false, 'no "Please describe" without Other');
    } else {
      assert.fail(`unknown survey item type ${item.type}`);
    }
  }
  await page.click('#survey-submit');
}

// Next through the pages ("k / n"; empty for one page); Next on the last
// page submits, and the caller waits for the next phase. (Clicking again
// while that submit is in flight would wait on a disabled button.)
export async function instructions(page, pages, onPage = async () => {}) {
  for (let i = 0; i < 20; i += 1) {
    const [at, of] = (await page.locator('#page-counter').textContent()).split(' / ');
    pages.push(await pageRecord(page));
    await onPage(page, pages.at(-1));
    await page.click('#instructions-next');
    if (!of || at === of) return;
  }
  assert.fail('the instructions have at most 20 pages');
}

export const stepOnScreen = (page) => page.evaluate(() => Number(document.querySelector('#world')?.dataset.step ?? -1));
export const waitForStep = (page, n, timeout = 30000) => page.waitForFunction(
  (k) => Number(document.querySelector('#world')?.dataset.step ?? -1) >= k, n, { timeout });

// Runs `press` and waits for the server's ack of a new event. (The page's
// body[data-acknowledged] counts per connection and keeps the last block's
// count until the new block's first ack, so the frames are read instead.)
export async function pressAcked(page, frames, press) {
  const from = frames.length;
  await press();
  for (let t = 0; !frames.slice(from).some((f) => f.type === 'ack'); t += 1) {
    assert.ok(t < 250, 'the server acknowledged the press');
    await page.waitForTimeout(20);
  }
}

// Records the WebSocket frames the training page receives (the states the
// page draws), for the verification oracle.
export function watchFrames(page) {
  const frames = [];
  page.on('websocket', (ws) => ws.on('framereceived', (f) => {
    try { frames.push(JSON.parse(f.payload)); } catch { /* binary or not JSON */ }
  }));
  return frames;
}

// Practice API answers, for the Sokoban solver.
export function watchPractice(page) {
  const views = [];
  page.on('response', async (r) => {
    if (!/\/api\/practice(\/|$)/.test(new URL(r.url()).pathname)) return;
    try { views.push(await r.json()); } catch { /* not JSON */ }
  });
  return views;
}

// The tutorial: the press each prompt asks for (the dog waits for it),
// then Finish once it is available, confirmed in its dialog.
export async function tutorial(page, frames) {
  const from = frames.findLastIndex((f) => f.type === 'welcome');
  const answered = new Set();
  for (let t = 0; ; t += 1) {
    assert.ok(t < 3000, 'Finish became available in the tutorial');
    const steps = frames.slice(from).filter((f) => f.type === 'step');
    for (const f of steps.filter((x) => x.prompt && !answered.has(x.prompt.id))) {
      answered.add(f.prompt.id);
      if (f.prompt.ask !== 'reward' && f.prompt.ask !== 'punish') continue;
      await waitForStep(page, f.index);
      const name = f.prompt.ask === 'reward' ? 'Reward' : 'Punish';
      await pressAcked(page, frames, () => page.getByRole('button', { name, exact: true }).click());
    }
    if (steps.at(-1)?.finish_available) break;
    await page.waitForTimeout(20);
  }
  await page.getByRole('button', { name: 'Finish training', exact: true }).click();
  await page.getByRole('dialog', { name: 'Finish training?' }).getByRole('button', { name: 'Yes, finish' }).click();
}

// Verification ("Move to the blue room", goal within N steps): oracle
// feedback with real clicks, Reward for each move that brings the dog
// closer to the blue room, Punish for the others. Returns once the server
// ended the attempt, with the attempt's last state and step.
export async function verification(page, phase, frames) {
  // This attempt's session: a welcome from a session without tutorial
  // prompts that no earlier attempt used.
  const opened = (frames.verificationSessions ??= new Set());
  const isNew = (f) => f.type === 'welcome' && !f.block?.tutorial && !opened.has(f.session_id);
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
    const button = page.getByRole('button', { name: closer ? 'Reward' : 'Punish', exact: true });
    // The block may end (goal reached) between the step and the click.
    const clicked = await button.click({ timeout: 2000 }).then(() => true, () => false);
    if (clicked) presses[closer ? 'reward' : 'punish'] += 1;
    presses.steps = f.index;
    before = after;
  }
}

// The page's title, text and images, for the studies' checks, once its
// headings passed (page_checks.js).
export async function pageRecord(page) {
  const headings = await assertHeadings(page);
  return page.evaluate((h) => ({
    type: document.body.dataset.phase,
    headings: h,
    title: h.find((x) => x.level === 1)?.text ?? '',
    text: document.querySelector('#flow-root').innerText,
    images: [...document.querySelectorAll('#flow-root img')].map((i) => ({ alt: i.alt, loaded: i.complete && i.naturalWidth > 0 })),
  }), headings);
}

// Goes through the pages up to the next training block and returns its
// phase. `handlers` (by phase type) answer a page instead of the built-in
// ones, or one they do not know (prompt, completion); a handler returns true
// to stop there, 'again' when the same phase comes back (a verification's
// next attempt). `onPage` sees every page first.
export async function walk(page, { frames, practiceViews, log, pages, onPage = async () => {}, handlers = {} }) {
  for (let n = 0; n < 40; n += 1) {
    await page.waitForFunction(() => document.querySelector('#phase-title'), null, { timeout: 20000 });
    const view = await flowView(page);
    const phase = view.phase;
    log.push(`${phase.index}:${phase.type}:${phase.id ?? ''}`);
    await page.waitForFunction((k) => `${document.body.dataset.phaseIndex}:${document.body.dataset.phase}` === k,
      `${phase.index}:${phase.type}`, { timeout: 10000 }); // the page shows the View's phase
    await page.evaluate(() => Promise.all([...document.images].map((i) => (i.complete ? null : new Promise((r) => { i.onload = r; i.onerror = r; })))));
    if (['training', 'tutorial', 'verification'].includes(phase.type)) {
      await page.waitForFunction(() => document.querySelector('#phase-title')?.textContent !== '', null, { timeout: 20000 });
    }
    if (phase.type !== 'instructions') {
      pages.push({ ...(await pageRecord(page)), id: phase.id });
      await onPage(page, pages.at(-1));
    }
    const key = await phaseKey(page);
    if (handlers[phase.type]) {
      const done = await handlers[phase.type](page, phase, frames);
      if (done === true) return phase;
      if (done !== 'again') await nextPhase(page, key); // 'again': the same phase comes back (a next attempt)
      continue;
    }
    switch (phase.type) {
      case 'consent': await consent(page); break;
      case 'colour_vision': await colourCheck(page, phase); break;
      case 'survey': await survey(page, phase); break;
      case 'instructions': await instructions(page, pages, onPage); break;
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
export async function practice(page, phase, views) {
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
      if (view.feedback.method === 'sfra' && turn === 0) {
        // The answer buttons are named by their words; the key is a hint beside them.
        for (const [name, key] of [['Positive reward', 'P'], ['Negative reward', 'N']]) {
          assert.equal(await page.getByRole('button', { name, exact: true }).getAttribute('aria-keyshortcuts'), key);
        }
      }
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
