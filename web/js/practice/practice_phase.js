// The page of a practice phase (Raza et al., section 7.3). The study shell
// calls runPracticePhase(root, phase) with the phase of GET /api/flow; it
// builds the page inside `root` and resolves with {stop_reason, passed} once
// the server says the phase ended (after that end was committed) and the
// participant pressed Continue. The server holds the game: the page sends
// moves or answers and shows what the server answers.
//
//   practice_control   arrow keys or on-screen arrows move the agent; the
//                      phase passes after the block's wins and losses
//   practice_feedback  a state and the agent's action; SfRA: reward/punish
//                      (P/N keys and buttons) after the move is shown; SfAA:
//                      the arrow of the action the participant would take,
//                      then the agent's move is shown
//
// Every word comes from the study (the phase's title and intro, the block's
// labels and texts); the defaults below are generic fall-backs only.
import { SokobanRenderer } from '../training/sokoban_renderer.js';
import { PracticeClient, PracticeError } from './practice_client.js';
import { renderRichText, takeTitle } from '../flow/rich_text.js';
import { fill } from '../flow/dom.js';
import { PICTURE_WORDS, sokobanText } from '../training/picture_text.js';

const DEFAULT_LABELS = {
  start: 'Start',
  continue: 'Continue',
  north: 'Up', south: 'Down', east: 'Right', west: 'Left',
  wins: 'Wins', losses: 'Losses', of: 'of',
  won: 'You won this game. A new game has started.',
  lost: 'The box is stuck: you lost this game. A new game has started.',
  blocked: 'That way is blocked.',
  reward: 'Positive', punish: 'Negative',
  streak: 'Correct in a row',
  correct: 'Correct.', wrong: 'Not correct.',
  agent_moved: 'The agent moved {action}.',
  agent_pushed: 'The agent moved {action} and pushed the box.',
  agent_blocked: 'The agent tried to move {action}, but the way is blocked: it stayed where it was.',
  input_paused: 'Keys are paused until the next move is shown.',
  next_game: 'A new game starts in a moment.',
  suggest: 'Which way should the agent move?',
  rate: 'Was that a good move?',
  control_keys: 'Use the arrow keys or the arrow buttons.',
  feedback_keys: 'Use the keys or the buttons.',
  focus_hint: 'Keys work while the practice area has focus.',
  retrying: 'Connection problem. Trying again…',
  passed: 'Practice complete.',
  failed: 'Something went wrong. Please reload the page.',
  board: 'The game board',
  ...PICTURE_WORDS,
};

const MOVES = [
  { move: 'north', key: 'ArrowUp', icon: '↑' },
  { move: 'west', key: 'ArrowLeft', icon: '←' },
  { move: 'south', key: 'ArrowDown', icon: '↓' },
  { move: 'east', key: 'ArrowRight', icon: '→' },
];
const MOVE_BY_KEY = Object.fromEntries(MOVES.map((m) => [m.key, m.move]));

const RESULT_SHOW_MS = 1500; // how long a won or lost board stays before the next game (or the end)
const FEEDBACK_SHOW_MS = 900; // how long an answer's verdict stays before the next item
const MOVE_MS = 140;
const ACTION_MS = 500;

function el(tag, attrs = {}, text = '') {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') node.className = v;
    else node.setAttribute(k, v);
  }
  if (text) node.textContent = text;
  return node;
}

function wait(ms) {
  return new Promise((resolve) => { setTimeout(resolve, ms); });
}

// The page's stylesheet, added once (index.html need not know about it).
function ensureStylesheet() {
  if (document.querySelector('link[data-practice-css]')) return;
  const link = el('link', { rel: 'stylesheet', href: new URL('../../css/practice.css', import.meta.url).href });
  link.dataset.practiceCss = '';
  document.head.append(link);
}

function buildArrowPad(labels) {
  const pad = el('div', { class: 'practice-arrows', role: 'group' });
  const buttons = {};
  for (const { move, icon } of MOVES) {
    const button = el('button', { type: 'button', class: `practice-arrow ${move}`, 'data-move': move });
    button.append(el('span', { class: 'practice-icon', 'aria-hidden': 'true' }, icon), el('span', {}, labels[move]));
    button.setAttribute('aria-keyshortcuts', MOVES.find((m) => m.move === move).key);
    buttons[move] = button;
    pad.append(button);
  }
  return { pad, buttons };
}

function setEnabled(buttons, enabled) {
  for (const b of Object.values(buttons)) b.disabled = !enabled;
}

export function runPracticePhase(root, phase) {
  ensureStylesheet();
  const params = phase?.params ?? {};
  const labels = { ...DEFAULT_LABELS, ...(params.block?.labels ?? {}) };
  return new Promise((resolve, reject) => {
    const ui = {};
    // One heading: the intro's own leading heading is the page's title (or the phase's title).
    const intro = takeTitle(params.title, params.intro);
    ui.heading = el('h1', { class: 'practice-title', id: 'phase-title', tabindex: '-1' }, intro.title);
    ui.intro = el('div', { class: 'practice-intro' });
    ui.intro.append(renderRichText(intro.nodes));
    ui.start = el('button', { type: 'button', class: 'practice-start' }, labels.start);
    ui.network = el('p', { class: 'practice-network', role: 'status', 'aria-live': 'polite' });
    root.replaceChildren(ui.heading, ui.intro, ui.start, ui.network);
    ui.start.focus();

    const client = new PracticeClient({
      onRetrying: (on) => { ui.network.textContent = on ? labels.retrying : ''; },
    });

    const fail = (error) => {
      ui.network.textContent = labels.failed;
      reject(error);
    };

    // The server answered that this is no longer the current phase: if the
    // flow has moved past it, the phase ended (e.g. in another tab).
    const phaseMovedOn = async () => {
      try {
        const response = await fetch('api/flow', { credentials: 'same-origin' });
        const flow = await response.json();
        return (flow?.phase?.index ?? -1) > phase.index || flow?.status === 'completed';
      } catch {
        return false;
      }
    };

    const handleError = async (error) => {
      if (error instanceof PracticeError && error.status === 409 && await phaseMovedOn()) {
        resolve({ stop_reason: 'passed', passed: true });
        return;
      }
      fail(error);
    };

    const finish = (view) => {
      ui.game?.remove();
      const done = el('section', { class: 'practice-done' });
      const text = view.texts?.passed ?? [];
      if (text.length) done.append(renderRichText(text));
      else done.append(el('p', {}, labels.passed));
      const next = el('button', { type: 'button', class: 'practice-start' }, labels.continue);
      next.addEventListener('click', () => resolve({ stop_reason: 'passed', passed: true }), { once: true });
      done.append(next);
      root.replaceChildren(ui.heading, done, ui.network);
      next.focus();
    };

    const buildGame = (view) => {
      ui.game = el('section', { class: 'practice-area', id: 'practice-area', tabindex: '0' });
      ui.progress = el('p', { class: 'practice-progress', id: 'practice-progress' });
      ui.stage = el('div', { class: 'practice-stage' });
      ui.canvas = el('canvas', { class: 'practice-board', id: 'practice-board', width: '420', height: '420', role: 'img', 'aria-label': labels.board });
      // The board's name says what it shows (updated with every move).
      ui.describe = (state) => ui.canvas.setAttribute('aria-label', sokobanText(view.environment, state, labels));
      ui.stage.append(ui.canvas);
      ui.prompt = el('p', { class: 'practice-prompt', id: 'practice-prompt' });
      ui.status = el('p', { class: 'practice-status', id: 'practice-status', role: 'status', 'aria-live': 'polite' });
      ui.retry = el('div', { class: 'practice-retry', id: 'practice-retry' });
      ui.controls = el('div', { class: 'practice-controls' });
      ui.legend = el('p', { class: 'practice-legend' });
      ui.game.append(ui.progress, ui.stage, ui.status, ui.prompt, ui.controls, ui.retry, ui.legend);
      root.replaceChildren(ui.heading, ui.game, ui.network);
      ui.renderer = new SokobanRenderer(ui.canvas, view.environment);
      const draw = ui.renderer.draw.bind(ui.renderer);
      const animate = ui.renderer.animate.bind(ui.renderer);
      ui.renderer.draw = (state) => { ui.describe(state); draw(state); };
      ui.renderer.animate = (from, to, ms) => { ui.describe(to); return animate(from, to, ms); };
      ui.renderer.draw(view.state);
      ui.game.focus();
    };

    // practice_control: moves queue (a few) while one is in flight.
    const runControl = (first) => {
      buildGame(first);
      const { pad, buttons } = buildArrowPad(labels);
      ui.controls.append(pad);
      ui.legend.textContent = `${labels.control_keys} ${labels.focus_hint}`;
      let seq = first.seq;
      const queue = [];
      let sending = false;
      const showProgress = (v) => {
        const c = v.control;
        ui.progress.textContent = `${labels.wins}: ${c.wins} ${labels.of} ${c.wins_needed} · ${labels.losses}: ${c.losses} ${labels.of} ${c.losses_needed}`;
      };
      showProgress(first);
      ui.game.dataset.seq = String(seq);

      const send = async () => {
        if (sending) return;
        sending = true;
        try {
          while (queue.length) {
            const { move, input } = queue.shift();
            seq += 1;
            const view = await client.move({ phase_index: phase.index, seq, action: move, input, client_time_ms: performance.now() });
            seq = Math.max(seq, view.seq);
            const last = view.last;
            if (last && !view.duplicate) {
              if (last.result === 'win' || last.result === 'loss') {
                queue.length = 0; // presses made before the game ended do not carry into the next one
                await ui.renderer.animate(last.before, last.after, MOVE_MS);
                // The ended game stays on the board for a moment (the box on
                // the goal, or stuck), the last one too, before anything new.
                const outcome = labels[last.result === 'win' ? 'won' : 'lost'];
                ui.status.textContent = view.ended ? outcome : `${outcome} ${labels.next_game}`;
                showProgress(view);
                setEnabled(buttons, false);
                await wait(RESULT_SHOW_MS);
                if (view.ended) { finish(view); return; }
                setEnabled(buttons, true);
                ui.renderer.draw(view.state);
                queue.length = 0;
              } else {
                ui.status.textContent = last.result === 'blocked' ? labels.blocked : '';
                await ui.renderer.animate(last.before, last.after, MOVE_MS);
              }
            } else {
              ui.renderer.draw(view.state);
            }
            showProgress(view);
            if (view.ended) { finish(view); return; }
            ui.game.dataset.seq = String(seq); // the last input the page has shown the outcome of
          }
        } catch (error) {
          await handleError(error);
        } finally {
          sending = false;
        }
      };
      const press = (move, input) => {
        if (queue.length >= 3 || Object.values(buttons)[0].disabled) return;
        queue.push({ move, input });
        send();
      };
      for (const [move, button] of Object.entries(buttons)) {
        button.addEventListener('click', (event) => press(move, event.detail === 0 ? 'key' : 'button'));
      }
      ui.game.addEventListener('keydown', (event) => {
        const move = MOVE_BY_KEY[event.key];
        if (!move || event.repeat && queue.length) return;
        event.preventDefault();
        press(move, 'key');
      });
    };

    // practice_feedback: one item at a time.
    const runFeedback = (first) => {
      buildGame(first);
      const method = first.feedback.method;
      const keys = first.feedback.keys;
      let buttons;
      if (method === 'sfra') {
        const pair = el('div', { class: 'practice-pair', role: 'group' });
        const make = (kind, key) => {
          // The name is the word; the key is a hint outside it (aria-keyshortcuts).
          const b = el('button', { type: 'button', class: `practice-answer ${kind}`, 'data-answer': kind,
            'aria-keyshortcuts': key.toUpperCase() });
          b.append(el('span', {}, labels[kind]), el('kbd', { class: 'practice-key', 'aria-hidden': 'true' }, key.toUpperCase()));
          return b;
        };
        buttons = { reward: make('reward', keys.reward), punish: make('punish', keys.punish) };
        pair.append(buttons.reward, buttons.punish);
        ui.controls.append(pair);
      } else {
        const arrows = buildArrowPad(labels);
        buttons = arrows.buttons;
        ui.controls.append(arrows.pad);
      }
      ui.legend.textContent = `${method === 'sfra' ? labels.feedback_keys : labels.control_keys} ${labels.focus_hint}`;
      let seq = first.seq;
      let view = first;
      let answering = true; // until an item is shown (keys then say input is paused)
      setEnabled(buttons, false);

      const showProgress = (v) => {
        ui.progress.textContent = `${labels.streak}: ${v.feedback.streak} ${labels.of} ${v.feedback.required_streak}`;
      };
      // What the agent's move did (the server says: moved, pushed the box,
      // or stayed put against a wall), in the study's words.
      const movedText = (item) => {
        const template = labels[`agent_${item.result ?? 'moved'}`] ?? labels.agent_moved;
        const action = (labels[item.action] ?? item.action).toLocaleLowerCase();
        return template.includes('{action}') ? fill(template, { action }) : `${template} ${action}.`;
      };
      // While a verdict shows, the buttons are off; a key pressed then is
      // not lost silently: the line under the board says input is paused.
      const pausedCue = () => {
        ui.prompt.textContent = labels.input_paused;
        ui.prompt.classList.add('paused');
      };

      // Shows view's item: SfRA plays the agent's move first, SfAA waits.
      const showItem = async (v) => {
        view = v;
        const item = v.feedback.item;
        showProgress(v);
        ui.renderer.draw(item.state);
        ui.prompt.classList.remove('paused');
        if (method === 'sfra') {
          ui.prompt.textContent = '';
          await wait(250);
          await ui.renderer.animate(item.state, item.next_state, ACTION_MS);
          ui.prompt.textContent = `${movedText(item)} ${labels.rate}`;
        } else {
          ui.prompt.textContent = labels.suggest;
        }
        answering = false;
        setEnabled(buttons, true);
        ui.game.dataset.item = String(item.number); // ready for this item's answer
      };

      const answer = async (value, input) => {
        if (answering) return;
        answering = true;
        setEnabled(buttons, false);
        const item = view.feedback.item;
        seq += 1;
        const body = { phase_index: phase.index, seq, item: item.number, input, client_time_ms: performance.now() };
        if (method === 'sfra') body.feedback = value;
        else body.action = value;
        let next;
        try {
          next = await client.answer(body);
        } catch (error) {
          if (error instanceof PracticeError && error.status === 409 && error.body?.view) {
            seq = error.body.view.seq;
            await showItem(error.body.view);
            return;
          }
          await handleError(error);
          return;
        }
        seq = Math.max(seq, next.seq);
        const last = next.last;
        if (last && !next.duplicate) {
          ui.status.replaceChildren();
          const verdict = el('span', { class: `practice-verdict ${last.correct ? 'correct' : 'wrong'}` });
          verdict.append(el('span', { 'aria-hidden': 'true' }, last.correct ? '✓ ' : '✗ '),
            document.createTextNode(last.correct ? labels.correct : labels.wrong));
          ui.status.append(verdict);
          ui.retry.replaceChildren();
          if (!last.correct) ui.retry.append(renderRichText(next.texts?.retry ?? []));
          showProgress(next);
          if (method === 'sfaa') {
            ui.prompt.textContent = movedText(item);
            await ui.renderer.animate(item.state, item.next_state, ACTION_MS);
          }
          if (next.ended) { await wait(FEEDBACK_SHOW_MS / 2); finish(next); return; }
          await wait(FEEDBACK_SHOW_MS);
        }
        if (next.ended) { finish(next); return; }
        await showItem(next);
      };

      for (const [value, button] of Object.entries(buttons)) {
        button.addEventListener('click', (event) => answer(value, event.detail === 0 ? 'key' : 'button'));
      }
      ui.game.addEventListener('keydown', (event) => {
        if (event.repeat) return;
        if (method === 'sfra') {
          const key = event.key.toLowerCase();
          const value = key === keys.reward ? 'reward' : key === keys.punish ? 'punish' : null;
          if (!value) return;
          event.preventDefault();
          if (!buttons[value].disabled) answer(value, 'key');
          else if (answering) pausedCue();
        } else {
          const move = MOVE_BY_KEY[event.key];
          if (!move) return;
          event.preventDefault();
          if (!buttons[move].disabled) answer(move, 'key');
          else if (answering) pausedCue();
        }
      });
      showItem(first);
    };

    ui.start.addEventListener('click', async () => {
      ui.start.disabled = true;
      let view;
      try {
        view = await client.view();
      } catch (error) {
        ui.start.disabled = false;
        await handleError(error);
        return;
      }
      if (view.ended) { finish(view); return; }
      if (view.type === 'practice_control') runControl(view);
      else runFeedback(view);
    }, { once: false });
  });
}
