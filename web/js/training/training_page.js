// The trainer page's fixed skeleton: header (the page's h1, the command;
// the block's place and the step count, with a progress bar when the block
// has a step limit), the training area (canvas with its pause overlay, the
// prompt and waiting lines, the controls, the key legend, the press
// confirmation, the Finish dialog) and the connection status. Every line
// that changes while the agent moves has its height reserved in
// training.css, so nothing shifts.
export function el(tag, attrs = {}, text = '') {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') node.className = v;
    else node.setAttribute(k, v);
  }
  if (text) node.textContent = text;
  return node;
}

function finishDialog() {
  const dialog = el('dialog', { class: 'finish-dialog', id: 'finish-dialog', 'aria-labelledby': 'finish-dialog-title',
    'aria-describedby': 'finish-dialog-text' });
  const title = el('h2', { id: 'finish-dialog-title' });
  const text = el('p', { id: 'finish-dialog-text' });
  const confirm = el('button', { type: 'button', id: 'finish-confirm', class: 'dialog-confirm' });
  const cancel = el('button', { type: 'button', id: 'finish-cancel', class: 'dialog-cancel' });
  dialog.append(title, text, el('div', { class: 'dialog-actions' }));
  dialog.lastChild.append(confirm, cancel);
  return { dialog, title, text, confirm, cancel };
}

export function buildPage(root) {
  const ui = {};
  ui.header = el('div', { class: 'training-header' });
  ui.progress = el('div', { class: 'training-progress' });
  ui.blockLabel = el('p', { class: 'training-block', id: 'training-block' });
  ui.stepCount = el('p', { class: 'training-steps', id: 'training-steps' });
  ui.progress.append(ui.blockLabel, ui.stepCount);
  ui.bar = el('progress', { class: 'training-bar', id: 'training-bar', hidden: '' });
  // The command is the page's heading: what this page asks the participant to teach.
  ui.command = el('h1', { class: 'command', id: 'phase-title', tabindex: '-1' });
  ui.header.append(ui.progress, ui.bar, ui.command);

  ui.area = el('section', { class: 'trainer', id: 'trainer', tabindex: '0' });
  ui.stage = el('div', { class: 'stage' });
  ui.canvas = el('canvas', { class: 'world', id: 'world', width: '540', height: '540', role: 'img' });
  ui.overlay = el('div', { class: 'pause-overlay', id: 'pause-overlay', hidden: '' });
  ui.overlayText = el('p', { class: 'pause-title' });
  ui.overlayReason = el('p', { class: 'pause-reason', id: 'pause-reason' });
  ui.continueButton = el('button', { type: 'button', id: 'continue', class: 'continue' });
  ui.overlay.append(ui.overlayText, ui.overlayReason, ui.continueButton);
  ui.stage.append(ui.canvas, ui.overlay);

  ui.panel = el('div', { class: 'trainer-panel' });
  ui.note = el('div', { class: 'tutorial-prompt', id: 'tutorial-prompt', role: 'status', 'aria-live': 'polite' });
  ui.waiting = el('p', { class: 'waiting', id: 'waiting', role: 'status', 'aria-live': 'polite' });
  ui.controls = el('div', { class: 'controls', id: 'controls' });
  // Reward/Punish exist (disabled) from the start, so a page that is refused
  // before any welcome still shows the trainer; an action block swaps them
  // for the arrow pad.
  ui.feedbackPair = el('div', { class: 'feedback-pair' });
  ui.reward = el('button', { type: 'button', id: 'reward', class: 'feedback reward', disabled: '' });
  ui.punish = el('button', { type: 'button', id: 'punish', class: 'feedback punish', disabled: '' });
  ui.feedbackPair.append(ui.reward, ui.punish);
  ui.controls.append(ui.feedbackPair);
  ui.finishNote = el('p', { class: 'finish-note', id: 'finish-note', role: 'status', 'aria-live': 'polite' });
  ui.legend = el('div', { class: 'legend', id: 'legend' });
  ui.legendTitle = el('p', { class: 'legend-title' });
  ui.legendList = el('ul', { class: 'legend-keys' });
  ui.focusHint = el('p', { class: 'legend-hint' });
  ui.legend.append(ui.legendTitle, ui.legendList, ui.focusHint);
  ui.confirm = el('p', { class: 'confirm', id: 'confirm', role: 'status', 'aria-live': 'polite' });
  ui.finish = finishDialog();
  ui.panel.append(ui.note, ui.waiting, ui.controls, ui.finishNote, ui.confirm, ui.legend);
  ui.area.append(ui.stage, ui.panel, ui.finish.dialog);

  ui.status = el('p', { class: 'connection', id: 'connection', role: 'status', 'aria-live': 'polite' });
  root.replaceChildren(ui.header, ui.area, ui.status);
  return ui;
}
