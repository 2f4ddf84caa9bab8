// The trainer page's fixed skeleton: header (block and step count, the
// command), the training area (canvas with its pause overlay, the note line,
// the controls, the key legend, the press confirmation) and the connection
// status. Every line that changes while the agent moves has its height
// reserved in training.css, so nothing shifts.
export function el(tag, attrs = {}, text = '') {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') node.className = v;
    else node.setAttribute(k, v);
  }
  if (text) node.textContent = text;
  return node;
}

export function buildPage(root) {
  const ui = {};
  ui.header = el('div', { class: 'training-header' });
  ui.progress = el('div', { class: 'training-progress' });
  ui.blockLabel = el('p', { class: 'training-block', id: 'training-block' });
  ui.stepCount = el('p', { class: 'training-steps', id: 'training-steps' });
  ui.progress.append(ui.blockLabel, ui.stepCount);
  ui.command = el('p', { class: 'command', id: 'command' });
  ui.header.append(ui.progress, ui.command);

  ui.area = el('section', { class: 'trainer', id: 'trainer', tabindex: '0' });
  ui.stage = el('div', { class: 'stage' });
  ui.canvas = el('canvas', { class: 'world', id: 'world', width: '540', height: '540', role: 'img' });
  ui.overlay = el('div', { class: 'pause-overlay', id: 'pause-overlay', hidden: '' });
  ui.overlayText = el('p', { class: 'pause-title' });
  ui.continueButton = el('button', { type: 'button', id: 'continue', class: 'continue' });
  ui.overlay.append(ui.overlayText, ui.continueButton);
  ui.stage.append(ui.canvas, ui.overlay);

  ui.panel = el('div', { class: 'trainer-panel' });
  ui.note = el('p', { class: 'tutorial-prompt', id: 'tutorial-prompt', role: 'status', 'aria-live': 'polite' });
  ui.controls = el('div', { class: 'controls', id: 'controls' });
  // Reward/Punish exist (disabled) from the start, so a page that is refused
  // before any welcome still shows the trainer; an action block swaps them
  // for the arrow pad.
  ui.feedbackPair = el('div', { class: 'feedback-pair' });
  ui.reward = el('button', { type: 'button', id: 'reward', class: 'feedback reward', disabled: '' });
  ui.punish = el('button', { type: 'button', id: 'punish', class: 'feedback punish', disabled: '' });
  ui.feedbackPair.append(ui.reward, ui.punish);
  ui.controls.append(ui.feedbackPair);
  ui.legend = el('div', { class: 'legend', id: 'legend' });
  ui.legendTitle = el('p', { class: 'legend-title' });
  ui.legendList = el('ul', { class: 'legend-keys' });
  ui.focusHint = el('p', { class: 'legend-hint' });
  ui.legend.append(ui.legendTitle, ui.legendList, ui.focusHint);
  ui.confirm = el('p', { class: 'confirm', id: 'confirm', role: 'status', 'aria-live': 'polite' });
  ui.panel.append(ui.note, ui.controls, ui.confirm, ui.legend);
  ui.area.append(ui.stage, ui.panel);

  ui.status = el('p', { class: 'connection', id: 'connection', role: 'status', 'aria-live': 'polite' });
  root.replaceChildren(ui.header, ui.area, ui.status);
  return ui;
}
