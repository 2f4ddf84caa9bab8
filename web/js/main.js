// The participant's training page: connects, draws each step when it
// arrives, and sends reward/punish presses for the step on screen.
import { Connection } from './connection.js';
import { CleanupRenderer } from './cleanup_renderer.js';
import { FeedbackControls } from './feedback_controls.js';
import { socketUrl } from './protocol.js';

const $ = (id) => document.getElementById(id);

const canvas = $('world');
const status = $('connection');
let renderer = null;
let shownStep = -1; // the index of the step the participant has seen drawn

const connection = new Connection(socketUrl(window.location));

const controls = new FeedbackControls({
  area: $('trainer'),
  rewardButton: $('reward'),
  punishButton: $('punish'),
  confirm: $('confirm'),
  keys: { reward: 'r', punish: 'p' },
  onPress: ({ value, input, t }) => {
    if (shownStep < 0) return false;
    connection.sendFeedback({ step: shownStep, value, input, t });
    return true;
  },
});
controls.setEnabled(false);

connection.addEventListener('welcome', ({ detail }) => {
  $('command').textContent = detail.command;
  $('command').hidden = false;
  controls.keys = detail.keys;
  $('reward-key').textContent = detail.keys.reward.toUpperCase();
  $('punish-key').textContent = detail.keys.punish.toUpperCase();
  renderer = new CleanupRenderer(canvas, detail.environment);
  requestAnimationFrame(() => renderer.draw(detail.state));
  status.textContent = 'Connected. Watch the dog and give feedback.';
  $('trainer').focus();
});

connection.addEventListener('step', ({ detail }) => {
  // The step counts as shown once it is drawn, not when it arrives.
  requestAnimationFrame(() => {
    renderer.draw(detail.state);
    shownStep = detail.index;
    canvas.dataset.step = String(detail.index);
    controls.setEnabled(true);
  });
});

connection.addEventListener('ack', () => {
  document.body.dataset.acknowledged = String(connection.acknowledged);
});

connection.addEventListener('error', ({ detail }) => {
  status.textContent = `The server said: ${detail.reason}`;
});

connection.addEventListener('close', () => {
  controls.setEnabled(false);
  status.textContent = 'The connection closed. Reload the page to continue.';
});

connection.open();
