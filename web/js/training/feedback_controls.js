// The Reward and Punish controls: two buttons and two keys. Keys count only
// while the training area has focus (the listener sits on the area, WCAG
// 2.1.4), a held key does not repeat, and every press is confirmed with an
// icon and a word.
export const REWARD_ICON = '\u2714';
export const PUNISH_ICON = '\u2716';

export class FeedbackControls {
  constructor({ area, rewardButton, punishButton, confirmation, keys, labels, onPress }) {
    this.confirmation = confirmation;
    this.keys = keys;
    this.labels = labels;
    this.onPress = onPress;
    this.buttons = [rewardButton, punishButton];
    this.enabled = false;
    rewardButton.addEventListener('click', () => this.#press(1, 'button'));
    punishButton.addEventListener('click', () => this.#press(-1, 'button'));
    area.addEventListener('keydown', (event) => this.#onKey(event));
  }

  setEnabled(enabled) {
    for (const button of this.buttons) button.disabled = !enabled;
    this.enabled = enabled;
  }

  #onKey(event) {
    if (event.altKey || event.ctrlKey || event.metaKey) return;
    const key = event.key.toLowerCase();
    const value = key === this.keys.reward ? 1 : key === this.keys.punish ? -1 : 0;
    if (value === 0) return;
    event.preventDefault();
    if (event.repeat) return; // a held key is one press
    this.#press(value, 'key');
  }

  #press(value, input) {
    const t = performance.now();
    if (!this.enabled) return;
    if (!this.onPress({ value, input, t })) return;
    if (value > 0) this.confirmation.show(REWARD_ICON, this.labels.reward_sent, 'reward');
    else this.confirmation.show(PUNISH_ICON, this.labels.punish_sent, 'punish');
  }
}
