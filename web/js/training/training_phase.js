// The trainer's page for one training-type phase. The study shell calls
// runTrainingPhase(root, phase); it builds the trainer inside `root`, runs
// the block over the WebSocket, and resolves with the server's outcome
// ({stop_reason, passed}) once the server says the block ended (which it
// does only after the outcome is committed).
//
// `phase` may carry {block_number, block_count} ("Command k of n"); a
// tutorial or verification says so instead. `t` is the study's wording (its
// "saving" text shows while the server waits for the database,
// docs/PROTOCOL.md "paused"). The renderer follows the block's domain
// (renderers.js); the controls follow its input: Reward/Punish for
// `feedback`, arrow keys and arrow buttons for `action`, plus "Finish
// training" where the block allows it. A tutorial's prompts come from the
// server with the steps they belong to (they follow what the agent did,
// docs/PROTOCOL.md). Every word shown comes from the server's welcome (the
// study's labels), with the defaults below only for fields a study leaves out.
import { Connection } from './connection.js';
import { createRenderer } from './renderers.js';
import { FeedbackControls, REWARD_ICON, PUNISH_ICON } from './feedback_controls.js';
import { ActionControls, ACTIONS } from './action_controls.js';
import { FinishControl, FINISH_ICON } from './finish_control.js';
import { PressConfirmation } from './press_confirmation.js';
import { PauseGuard } from './pause_guard.js';
import { PICTURE_WORDS, pictureText } from './picture_text.js';
import { socketUrl } from './protocol.js';
import { el, buildPage } from './training_page.js';
import { renderRichText } from '../flow/rich_text.js';
import { fill } from '../flow/dom.js';

const DEFAULT_LABELS = {
  reward: 'Reward', punish: 'Punish', finish: 'Finish training',
  reward_sent: 'Reward sent', punish_sent: 'Punish sent', finish_sent: 'Finishing…',
  up: 'Up', down: 'Down', left: 'Left', right: 'Right',
  suggest: 'Suggest the next move', suggestion_sent: '{action} suggested',
  keys: 'Keys', paused: 'Paused', continue: 'Click to continue', saving: 'Saving, please wait…',
  paused_hidden: 'The training stopped while this page was hidden.',
  paused_blur: 'The training stopped while this window was in the background.',
  paused_focus: 'The training stopped because the training area lost focus: the keys work only there.',
  block: 'Block', of: 'of', step: 'Step', connecting: 'Connecting…',
  tutorial: 'Tutorial', verification: 'Practice task', progress: 'Progress through the training',
  reconnecting: 'Connection lost. Reconnecting…', ended: 'This block is over.',
  focus_hint: 'Keys work while the training area has focus.',
  waiting: 'The dog has stopped and is waiting for your feedback.',
  finish_title: 'Finish training?',
  finish_question: 'When you finish, the dog stops learning this command, and you cannot come back to it.',
  finish_confirm: 'Yes, finish', finish_cancel: 'Keep training',
  finish_locked_steps: 'You can finish training from step {step} on.',
  finish_locked_seconds: 'You can finish training after {seconds} seconds of training.',
  round_win: 'The box is on the goal. A new round starts.',
  round_loss: 'The box is stuck. A new round starts.',
  ...PICTURE_WORDS,
};

// A button's name is its word; the key is a visible hint outside the name
// (aria-keyshortcuts tells assistive technology about it).
function labelButton(button, icon, word, key) {
  const parts = [el('span', { class: 'icon', 'aria-hidden': 'true' }, icon), document.createTextNode(' '),
    el('span', { class: 'word' }, word)];
  if (key) {
    parts.push(el('kbd', { class: 'key-hint', 'aria-hidden': 'true' }, key.toUpperCase()));
    button.setAttribute('aria-keyshortcuts', key.length === 1 ? key.toUpperCase() : key);
  }
  button.replaceChildren(...parts);
}

function legendItem(keys, word) {
  const item = el('li');
  for (const key of keys) item.append(el('kbd', {}, key), document.createTextNode(' '));
  item.append(document.createTextNode(word));
  return item;
}

function fillLegend(ui, labels, block) {
  const items = [];
  if (block.input === 'action') {
    items.push(legendItem(ACTIONS.map((a) => a.icon), labels.suggest));
  } else {
    items.push(legendItem([block.keys.reward.toUpperCase()], labels.reward));
    items.push(legendItem([block.keys.punish.toUpperCase()], labels.punish));
  }
  if (block.finish_allowed && block.keys.finish) {
    items.push(legendItem([block.keys.finish.toUpperCase()], labels.finish));
  }
  ui.legendTitle.textContent = `${labels.keys}:`;
  ui.legendList.replaceChildren(...items);
  ui.focusHint.textContent = labels.focus_hint;
}

// The line above the controls: a tutorial prompt (rich text from the study)
// or a renderer's note; `state` marks an open request or a settled one.
function showNote(ui, nodes, state) {
  ui.note.replaceChildren(renderRichText(nodes));
  ui.note.dataset.state = state ?? '';
}

export function runTrainingPhase(root, phase = {}, t = null) {
  return new Promise((resolve, reject) => {
    const ui = buildPage(root);
    let labels = { ...DEFAULT_LABELS };
    labelButton(ui.reward, REWARD_ICON, labels.reward);
    labelButton(ui.punish, PUNISH_ICON, labels.punish);
    let renderer = null;
    let block = null;
    let environment = null;
    let shownStep = -1; // the step the participant has seen drawn
    let maxSteps = null;
    let prompt = null; // {nodes, state}: the tutorial's current words
    let note = null; // a renderer's words for the current step (a label key)
    let inputs = []; // the block's controls, built on the first welcome
    let finish = null;
    let facing = null; // the way the agent last moved (a Cleanup state does not keep it)
    let dialogOpen = false;
    let ended = false;
    let saving = false; // the server holds the block until its rows are stored
    const connection = new Connection(socketUrl(window.location));
    const confirmation = new PressConfirmation(ui.confirm);
    ui.status.textContent = labels.connecting;

    const setEnabled = (enabled) => {
      for (const control of inputs) control.setEnabled(enabled && !ended && !dialogOpen);
    };
    const canPress = () => shownStep >= 0 && !pause.paused && !ended && !dialogOpen && !saving;
    const blockKeys = () => (block ? [block.keys.reward, block.keys.punish, block.keys.finish].filter(Boolean) : []);

    const pause = new PauseGuard({
      area: ui.area, overlay: ui.overlay, button: ui.continueButton, reasonLine: ui.overlayReason,
      isKey: (event) => blockKeys().includes(event.key.toLowerCase()) || (block?.input === 'action' && event.key.startsWith('Arrow')),
      onPause: (reason) => {
        setEnabled(false);
        connection.sendPlain('pause', { reason, t: performance.now() });
      },
      onResume: () => {
        connection.sendPlain('resume', { t: performance.now() });
        if (shownStep >= 0 && !saving) setEnabled(true);
        ui.area.focus();
      },
    });

    const lockedText = () => {
      const after = block?.finish_after ?? {};
      if (after.steps) return fill(labels.finish_locked_steps, { step: after.steps });
      if (after.seconds) return fill(labels.finish_locked_seconds, { seconds: after.seconds });
      return '';
    };

    // The controls of this block (built once; a resumed session's welcome
    // carries the same block).
    const buildControls = () => {
      if (block.input === 'action') {
        const buttons = {};
        const pad = el('div', { class: 'arrow-pad', role: 'group', 'aria-label': labels.suggest });
        for (const entry of ACTIONS) {
          const button = el('button', { type: 'button', class: `arrow ${entry.action}`, id: `suggest-${entry.action}`, disabled: '' });
          labelButton(button, entry.icon, labels[entry.label]);
          button.setAttribute('aria-keyshortcuts', entry.key);
          buttons[entry.action] = button;
          pad.append(button);
        }
        ui.feedbackPair.replaceWith(pad);
        inputs.push(new ActionControls({
          area: ui.area, buttons, confirmation, labels,
          onSuggest: ({ action, input, t }) => {
            if (!canPress()) return false;
            connection.sendReliable('suggest', { step: shownStep, action, input, t });
            return true;
          },
        }));
      } else {
        const { reward, punish } = ui;
        labelButton(reward, REWARD_ICON, labels.reward, block.keys.reward);
        labelButton(punish, PUNISH_ICON, labels.punish, block.keys.punish);
        inputs.push(new FeedbackControls({
          area: ui.area, rewardButton: reward, punishButton: punish, confirmation, keys: block.keys, labels,
          onPress: ({ value, input, t }) => {
            if (!canPress()) return false;
            connection.sendReliable('feedback', { step: shownStep, value, input, t });
            return true;
          },
        }));
      }
      if (block.finish_allowed) {
        const button = el('button', { type: 'button', id: 'finish', class: 'feedback finish', disabled: '' });
        labelButton(button, FINISH_ICON, labels.finish, block.keys.finish);
        ui.controls.append(button);
        finish = new FinishControl({
          area: ui.area, button, dialog: ui.finish, note: ui.finishNote, confirmation, key: block.keys.finish, labels,
          onAttempt: (t) => connection.sendReliable('finish', { step: shownStep, t }),
          onFinish: (t) => connection.sendReliable('finish', { step: shownStep, t }),
          onDialog: (open) => {
            // The dog waits while the participant decides.
            dialogOpen = open;
            pause.hold(open);
            // Paused meanwhile for another reason (the window lost focus): "Click to continue" resumes.
            if (!open && pause.paused) return;
            connection.sendPlain(open ? 'pause' : 'resume', { reason: 'confirm', t: performance.now() });
            setEnabled(!open);
            if (!open) ui.area.focus();
          },
        });
        finish.setAvailable(block.finish_available ?? true, lockedText());
        inputs.push(finish);
      }
      fillLegend(ui, labels, block);
    };

    const phaseLabel = () => {
      if (phase.type === 'tutorial') return labels.tutorial;
      if (phase.type === 'verification') return labels.verification;
      if (phase.block_number && phase.block_count) return `${labels.block} ${phase.block_number} ${labels.of} ${phase.block_count}`;
      return '';
    };

    // The step count (always; "of N" and a bar when the block has a step
    // limit), the waiting line and the picture's words.
    const showStep = (index, state, waiting) => {
      const shown = Math.max(index + 1, 0);
      if (maxSteps) {
        ui.stepCount.textContent = `${labels.step} ${Math.min(shown, maxSteps)} ${labels.of} ${maxSteps}`;
        ui.bar.value = Math.min(shown, maxSteps);
      } else {
        ui.stepCount.textContent = `${labels.step} ${shown}`;
      }
      ui.waiting.textContent = waiting ? labels.waiting : '';
      ui.waiting.classList.toggle('active', Boolean(waiting));
      if (note) showNote(ui, [{ kind: 'p', inline: [{ text: labels[note] ?? '' }] }], 'note');
      else if (prompt) showNote(ui, prompt.nodes, prompt.state);
      else showNote(ui, [], '');
      const pictured = facing && state?.agent ? { ...state, agent: { ...state.agent, direction: facing } } : state;
      ui.canvas.setAttribute('aria-label', pictureText(block?.domain, environment, pictured, labels));
    };
    const markAsked = (ask) => {
      ui.reward.classList.toggle('asked', ask === 'reward');
      ui.punish.classList.toggle('asked', ask === 'punish');
    };
    const takePrompt = (p) => {
      if (!p) return;
      prompt = { nodes: p.text ?? [], state: p.ask && p.ask !== 'none' ? 'asking' : 'shown' };
      markAsked(p.ask);
    };

    connection.addEventListener('welcome', ({ detail }) => {
      const first = inputs.length === 0;
      if (first) {
        block = detail.block;
        labels = { ...DEFAULT_LABELS, ...(block.labels ?? {}) };
        maxSteps = block.max_steps ?? null;
        environment = { ...detail.environment, sprites: detail.environment?.sprites ?? block.sprites };
        ui.command.textContent = block.command ?? '';
        ui.blockLabel.textContent = phaseLabel();
        if (maxSteps) {
          ui.bar.max = maxSteps;
          ui.bar.value = 0;
          ui.bar.setAttribute('aria-label', labels.progress);
          ui.bar.hidden = false;
        }
        ui.area.setAttribute('aria-label', `${block.command ?? ''} ${labels.focus_hint}`.trim());
        pause.setLabels(labels);
        buildControls();
      }
      // One renderer per page: a resumed session has the same environment,
      // and a second renderer would race the first one's animation frames.
      if (!renderer) {
        renderer = createRenderer(ui.canvas, block, detail.environment, { onNote: (key) => { note = key; } });
        ui.canvas.dataset.domain = block.domain;
      }
      const state = detail.state;
      requestAnimationFrame(() => renderer.drawState(state));
      shownStep = detail.step;
      takePrompt(detail.prompt);
      if (detail.prompt_said) prompt = { nodes: detail.prompt_said.text ?? [], state: detail.prompt_said.outcome };
      finish?.setAvailable(detail.block.finish_available ?? true, lockedText());
      showStep(shownStep, state, false);
      if (shownStep >= 0) ui.canvas.dataset.step = String(shownStep);
      connection.resendAll(detail.next_seq);
      ui.status.textContent = '';
      saving = false; // the server says so again if it still waits for the database
      delete document.body.dataset.saving;
      document.body.dataset.sessionId = detail.session_id;
      if (!pause.paused) {
        ui.area.focus();
        if (shownStep >= 0) setEnabled(true);
      }
      pause.check();
    });

    connection.addEventListener('step', ({ detail }) => {
      // The step counts as shown once it is drawn, not when it arrives; the
      // frame's time goes back to the server as the render acknowledgement.
      requestAnimationFrame((frameTime) => {
        if (!renderer) return;
        renderer.drawStep(detail, frameTime);
        shownStep = detail.index;
        ui.canvas.dataset.step = String(detail.index);
        if (detail.prompt) takePrompt(detail.prompt);
        if (['north', 'south', 'east', 'west'].includes(detail.action) && block?.domain === 'cleanup') facing = detail.action;
        if (typeof detail.finish_available === 'boolean') finish?.setAvailable(detail.finish_available, lockedText());
        showStep(detail.index, detail.state, detail.action === 'noop');
        connection.sendPlain('rendered', { step: detail.index, t: frameTime, drawn: performance.now() });
        if (!pause.paused && !saving) setEnabled(true);
      });
    });

    // A tutorial prompt was answered (or its time ran out): its words say
    // what was right, until the next prompt.
    connection.addEventListener('prompt_end', ({ detail }) => {
      prompt = detail.text?.length ? { nodes: detail.text, state: detail.outcome } : null;
      markAsked(null);
      if (!note) showNote(ui, prompt?.nodes ?? [], prompt?.state);
    });

    connection.addEventListener('finish_refused', () => {
      finish?.refused(lockedText());
    });

    // The server pauses the block itself only to wait for the database
    // (reason "saving"); the other reasons are the page's own.
    connection.addEventListener('paused', ({ detail }) => {
      if (detail.reason !== 'saving') return;
      saving = true;
      document.body.dataset.saving = 'true';
      setEnabled(false);
      ui.status.textContent = t ? t('saving') : labels.saving;
    });
    connection.addEventListener('resumed', () => {
      if (!saving) return;
      saving = false;
      delete document.body.dataset.saving;
      ui.status.textContent = '';
      if (!pause.paused && shownStep >= 0) setEnabled(true);
    });

    connection.addEventListener('ack', () => {
      document.body.dataset.acknowledged = String(connection.acknowledged);
    });
    connection.addEventListener('error', ({ detail }) => {
      ui.status.textContent = detail.reason;
    });
    connection.addEventListener('reconnecting', () => {
      setEnabled(false);
      ui.status.textContent = labels.reconnecting;
    });
    connection.addEventListener('ended', ({ detail }) => {
      setEnabled(false);
      ended = true;
      pause.stop();
      ui.status.textContent = labels.ended;
      connection.close();
      resolve({ stop_reason: detail.stop_reason, passed: detail.passed });
    });
    connection.addEventListener('close', ({ detail }) => {
      if (detail.code >= 4000 || detail.code === 1008) {
        setEnabled(false);
        ended = true;
        pause.stop();
        ui.status.textContent = detail.reason;
        reject(new Error(detail.reason || 'the training connection was refused'));
      }
    });
    connection.open();
  });
}
