// The trainer's page for one training-type phase. The study shell calls
// runTrainingPhase(root, phase); it builds the trainer inside `root`, runs
// the block over the WebSocket, and resolves with the server's outcome
// ({stop_reason, passed}) once the server says the block ended (which it
// does only after the outcome is committed).
//
// `phase` may carry {block_number, block_count} ("Block k of n"). Every word
// shown comes from the server's welcome (the study's labels), with the
// defaults below only for fields a study leaves out.
import { Connection } from './connection.js';
import { CleanupRenderer } from './cleanup_renderer.js';
import { FeedbackControls } from './feedback_controls.js';
import { PauseGuard } from './pause_guard.js';
import { socketUrl } from './protocol.js';

const DEFAULT_LABELS = {
  reward: 'Reward', punish: 'Punish', finish: 'Finish training',
  reward_sent: 'Reward sent', punish_sent: 'Punish sent',
  keys: 'Keys', paused: 'Paused', continue: 'Click to continue',
  block: 'Block', of: 'of', step: 'Step', connecting: 'Connecting…',
  reconnecting: 'Connection lost. Reconnecting…', ended: 'This block is over.',
  focus_hint: 'Keys work while the training area has focus.',
};

function el(tag, attrs = {}, text = '') {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') node.className = v;
    else node.setAttribute(k, v);
  }
  if (text) node.textContent = text;
  return node;
}

function buildPage(root) {
  const ui = {};
  ui.header = el('div', { class: 'training-header' });
  ui.blockLabel = el('p', { class: 'training-block', id: 'training-block' });
  ui.command = el('p', { class: 'command', id: 'command' });
  ui.stepCount = el('p', { class: 'training-steps', id: 'training-steps' });
  ui.header.append(ui.blockLabel, ui.command, ui.stepCount);
  ui.area = el('section', { class: 'trainer', id: 'trainer', tabindex: '0' });
  ui.stage = el('div', { class: 'stage' });
  ui.canvas = el('canvas', { class: 'world', id: 'world', width: '540', height: '540', role: 'img' });
  ui.overlay = el('div', { class: 'pause-overlay', id: 'pause-overlay', hidden: '' });
  ui.overlayText = el('p', { class: 'pause-title' });
  ui.continueButton = el('button', { type: 'button', id: 'continue', class: 'continue' });
  ui.overlay.append(ui.overlayText, ui.continueButton);
  ui.stage.append(ui.canvas, ui.overlay);
  ui.prompt = el('p', { class: 'tutorial-prompt', id: 'tutorial-prompt', role: 'status', 'aria-live': 'polite' });
  ui.controls = el('div', { class: 'controls' });
  ui.reward = el('button', { type: 'button', id: 'reward', class: 'feedback reward', disabled: '' });
  ui.punish = el('button', { type: 'button', id: 'punish', class: 'feedback punish', disabled: '' });
  ui.finish = el('button', { type: 'button', id: 'finish', class: 'feedback finish', disabled: '' });
  ui.controls.append(ui.reward, ui.punish);
  ui.legend = el('p', { class: 'legend', id: 'legend' });
  ui.confirm = el('p', { class: 'confirm', id: 'confirm', role: 'status', 'aria-live': 'polite' });
  ui.area.append(ui.stage, ui.prompt, ui.controls, ui.legend, ui.confirm);
  ui.status = el('p', { class: 'connection', id: 'connection', role: 'status', 'aria-live': 'polite' });
  root.replaceChildren(ui.header, ui.area, ui.status);
  return ui;
}

function labelButton(button, icon, word, key) {
  const iconSpan = el('span', { class: 'icon', 'aria-hidden': 'true' }, icon);
  const parts = [iconSpan, document.createTextNode(` ${word}`)];
  if (key) parts.push(el('kbd', { class: 'key-hint' }, key.toUpperCase()));
  button.replaceChildren(...parts);
}

function fillLegend(legend, labels, keys) {
  const parts = [document.createTextNode(`${labels.keys}: `)];
  const add = (key, word) => {
    parts.push(el('kbd', {}, key.toUpperCase()), document.createTextNode(` ${word}  `));
  };
  add(keys.reward, labels.reward);
  add(keys.punish, labels.punish);
  if (keys.finish) add(keys.finish, labels.finish);
  parts.push(document.createTextNode(labels.focus_hint));
  legend.replaceChildren(...parts);
}

export function runTrainingPhase(root, phase = {}) {
  return new Promise((resolve, reject) => {
    const ui = buildPage(root);
    let labels = { ...DEFAULT_LABELS };
    let renderer = null;
    let shownStep = -1; // the step the participant has seen drawn
    let maxSteps = null;
    let prompts = [];
    const connection = new Connection(socketUrl(window.location));
    ui.status.textContent = labels.connecting;

    const controls = new FeedbackControls({
      area: ui.area, rewardButton: ui.reward, punishButton: ui.punish, finishButton: ui.finish,
      confirm: ui.confirm, keys: { reward: 'p', punish: 'n' }, labels,
      onPress: ({ value, input, t }) => {
        if (shownStep < 0 || pause.paused) return false;
        connection.sendReliable('feedback', { step: shownStep, value, input, t });
        return true;
      },
      onFinish: () => connection.sendReliable('finish', { step: shownStep, t: performance.now() }),
    });
    controls.setEnabled(false);

    const pause = new PauseGuard({
      area: ui.area, overlay: ui.overlay, button: ui.continueButton,
      onPause: (reason) => {
        controls.setEnabled(false);
        connection.sendPlain('pause', { reason, t: performance.now() });
      },
      onResume: () => {
        connection.sendPlain('resume', { t: performance.now() });
        if (shownStep >= 0) controls.setEnabled(true);
        ui.area.focus();
      },
    });

    const showStep = (index) => {
      if (maxSteps) ui.stepCount.textContent = `${labels.step} ${Math.min(index + 1, maxSteps)} ${labels.of} ${maxSteps}`;
      const prompt = prompts.filter((p) => p.at_step <= index).pop();
      ui.prompt.textContent = prompt ? prompt.text : '';
    };

    connection.addEventListener('welcome', ({ detail }) => {
      const block = detail.block;
      labels = { ...DEFAULT_LABELS, ...(block.labels ?? {}) };
      controls.labels = labels;
      controls.keys = block.keys;
      maxSteps = block.max_steps ?? null;
      prompts = block.tutorial_prompts ?? [];
      ui.command.textContent = block.command;
      if (phase.block_number && phase.block_count) {
        ui.blockLabel.textContent = `${labels.block} ${phase.block_number} ${labels.of} ${phase.block_count}`;
      }
      labelButton(ui.reward, '\u2714', labels.reward, block.keys.reward);
      labelButton(ui.punish, '\u2716', labels.punish, block.keys.punish);
      if (block.finish_allowed) {
        labelButton(ui.finish, '\u23F9', labels.finish, block.keys.finish);
        ui.controls.append(ui.finish);
      } else {
        ui.finish.remove();
      }
      fillLegend(ui.legend, labels, block.keys);
      ui.area.setAttribute('aria-label', `${block.command}. ${labels.focus_hint}`);
      ui.canvas.setAttribute('aria-label', block.command);
      pause.setLabels(labels);
      renderer = new CleanupRenderer(ui.canvas, detail.environment);
      requestAnimationFrame(() => renderer.draw(detail.state));
      shownStep = detail.step;
      if (shownStep >= 0) showStep(shownStep);
      connection.resendAll(detail.next_seq);
      ui.status.textContent = '';
      document.body.dataset.sessionId = detail.session_id;
      if (!pause.paused) ui.area.focus();
      pause.check();
    });

    connection.addEventListener('step', ({ detail }) => {
      // The step counts as shown once it is drawn, not when it arrives; the
      // frame's time goes back to the server as the render acknowledgement.
      requestAnimationFrame((frameTime) => {
        renderer.draw(detail.state);
        shownStep = detail.index;
        ui.canvas.dataset.step = String(detail.index);
        showStep(detail.index);
        connection.sendPlain('rendered', { step: detail.index, t: frameTime, drawn: performance.now() });
        if (!pause.paused) controls.setEnabled(true);
      });
    });

    connection.addEventListener('ack', () => {
      document.body.dataset.acknowledged = String(connection.acknowledged);
    });
    connection.addEventListener('error', ({ detail }) => {
      ui.status.textContent = detail.reason;
    });
    connection.addEventListener('reconnecting', () => {
      controls.setEnabled(false);
      ui.status.textContent = labels.reconnecting;
    });
    connection.addEventListener('ended', ({ detail }) => {
      controls.setEnabled(false);
      pause.stop();
      ui.status.textContent = labels.ended;
      connection.close();
      resolve({ stop_reason: detail.stop_reason, passed: detail.passed });
    });
    connection.addEventListener('close', ({ detail }) => {
      if (detail.code >= 4000 || detail.code === 1008) {
        controls.setEnabled(false);
        pause.stop();
        ui.status.textContent = detail.reason;
        reject(new Error(detail.reason || 'the training connection was refused'));
      }
    });
    connection.open();
  });
}
