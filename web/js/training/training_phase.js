// The trainer's page for one training-type phase. The study shell calls
// runTrainingPhase(root, phase); it builds the trainer inside `root`, runs
// the block over the WebSocket, and resolves with the server's outcome
// ({stop_reason, passed}) once the server says the block ended (which it
// does only after the outcome is committed).
//
// `phase` may carry {block_number, block_count} ("Block k of n"); `t` is the
// study's wording (its "saving" text shows while the server waits for the
// database, docs/PROTOCOL.md "paused"). The
// renderer follows the block's domain (renderers.js); the controls follow its
// input: Reward/Punish for `feedback`, arrow keys and arrow buttons for
// `action`, plus "Finish training" where the block allows it. Every word
// shown comes from the server's welcome (the study's labels), with the
// defaults below only for fields a study leaves out.
import { Connection } from './connection.js';
import { createRenderer } from './renderers.js';
import { FeedbackControls, REWARD_ICON, PUNISH_ICON } from './feedback_controls.js';
import { ActionControls, ACTIONS } from './action_controls.js';
import { FinishControl, FINISH_ICON } from './finish_control.js';
import { PressConfirmation } from './press_confirmation.js';
import { PauseGuard } from './pause_guard.js';
import { socketUrl } from './protocol.js';
import { el, buildPage } from './training_page.js';

const DEFAULT_LABELS = {
  reward: 'Reward', punish: 'Punish', finish: 'Finish training',
  reward_sent: 'Reward sent', punish_sent: 'Punish sent', finish_sent: 'Finishing…',
  up: 'Up', down: 'Down', left: 'Left', right: 'Right',
  suggest: 'Suggest the next move', suggestion_sent: '{action} suggested',
  keys: 'Keys', paused: 'Paused', continue: 'Click to continue', saving: 'Saving, please wait…',
  block: 'Block', of: 'of', step: 'Step', connecting: 'Connecting…',
  reconnecting: 'Connection lost. Reconnecting…', ended: 'This block is over.',
  focus_hint: 'Keys work while the training area has focus.',
  round_win: 'The box is on the goal. A new round starts.',
  round_loss: 'The box is stuck. A new round starts.',
};

function labelButton(button, icon, word, key) {
  const parts = [el('span', { class: 'icon', 'aria-hidden': 'true' }, icon), document.createTextNode(` ${word}`)];
  if (key) parts.push(el('kbd', { class: 'key-hint' }, key.toUpperCase()));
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

export function runTrainingPhase(root, phase = {}, t = null) {
  return new Promise((resolve, reject) => {
    const ui = buildPage(root);
    let labels = { ...DEFAULT_LABELS };
    labelButton(ui.reward, REWARD_ICON, labels.reward);
    labelButton(ui.punish, PUNISH_ICON, labels.punish);
    let renderer = null;
    let shownStep = -1; // the step the participant has seen drawn
    let maxSteps = null;
    let prompts = [];
    let note = null; // a renderer's words for the current step (a label key)
    let inputs = []; // the block's controls, built on the first welcome
    let ended = false;
    let saving = false; // the server holds the block until its rows are stored
    const connection = new Connection(socketUrl(window.location));
    const confirmation = new PressConfirmation(ui.confirm);
    ui.status.textContent = labels.connecting;

    const setEnabled = (enabled) => {
      for (const control of inputs) control.setEnabled(enabled && !ended);
    };
    const canPress = () => shownStep >= 0 && !pause.paused && !ended && !saving;

    const pause = new PauseGuard({
      area: ui.area, overlay: ui.overlay, button: ui.continueButton,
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

    // The controls of this block (built once; a resumed session's welcome
    // carries the same block).
    const buildControls = (block) => {
      if (block.input === 'action') {
        const buttons = {};
        const pad = el('div', { class: 'arrow-pad', role: 'group', 'aria-label': labels.suggest });
        for (const entry of ACTIONS) {
          const button = el('button', { type: 'button', class: `arrow ${entry.action}`, id: `suggest-${entry.action}`, disabled: '' });
          labelButton(button, entry.icon, labels[entry.label]);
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
        const finish = el('button', { type: 'button', id: 'finish', class: 'feedback finish', disabled: '' });
        labelButton(finish, FINISH_ICON, labels.finish, block.keys.finish);
        ui.controls.append(finish);
        inputs.push(new FinishControl({
          area: ui.area, button: finish, confirmation, key: block.keys.finish, labels,
          onFinish: (t) => connection.sendReliable('finish', { step: shownStep, t }),
        }));
      }
      fillLegend(ui, labels, block);
    };

    const showStepText = (index) => {
      if (maxSteps) {
        ui.stepCount.textContent = `${labels.step} ${Math.min(index + 1, maxSteps)} ${labels.of} ${maxSteps}`;
      }
      // Before the first step (index -1) the count reads 0 and a prompt for step 0 shows.
      const prompt = prompts.filter((p) => p.at_step <= Math.max(index, 0)).pop();
      ui.note.textContent = note ? (labels[note] ?? '') : prompt ? prompt.text : '';
    };

    connection.addEventListener('welcome', ({ detail }) => {
      const block = detail.block;
      const first = inputs.length === 0;
      if (first) {
        labels = { ...DEFAULT_LABELS, ...(block.labels ?? {}) };
        maxSteps = block.max_steps ?? null;
        prompts = block.tutorial_prompts ?? [];
        ui.command.textContent = block.command ?? '';
        if (phase.block_number && phase.block_count) {
          ui.blockLabel.textContent = `${labels.block} ${phase.block_number} ${labels.of} ${phase.block_count}`;
        }
        ui.area.setAttribute('aria-label', `${block.command ?? ''} ${labels.focus_hint}`.trim());
        ui.canvas.setAttribute('aria-label', block.command ?? '');
        pause.setLabels(labels);
        buildControls(block);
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
      showStepText(shownStep);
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
        showStepText(detail.index);
        connection.sendPlain('rendered', { step: detail.index, t: frameTime, drawn: performance.now() });
        if (!pause.paused && !saving) setEnabled(true);
      });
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
