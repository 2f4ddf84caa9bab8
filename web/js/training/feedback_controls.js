// The Reward and Punish controls: two buttons and two keys, plus "Finish
// training" where the block allows it. Keys count only while the training
// area has focus (WCAG 2.1.4), a held key does not repeat, and every press
// is confirmed for about 300 ms with an icon and a word, never by colour alone.
const CONFIRM_MS = 300;

export class FeedbackControls {
  #confirmTimer = null;

  constructor({ area, rewardButton, punishButton, finishButton, confirm, keys, labels, onPress, onFinish }) {
    this.area = area;
    this.confirm = confirm;
    this.keys = keys;
    this.labels = labels;
    this.onPress = onPress;
    this.onFinish = onFinish;
    this.finishButton = finishButton;
    this.buttons = [rewardButton, punishButton];
    rewardButton.addEventListener('click', () => this.#press(1, 'button'));
    punishButton.addEventListener('click', () => this.#press(-1, 'button'));
    if (finishButton) finishButton.addEventListener('click', () => this.#finish());
    area.addEventListener('keydown', (event) => this.#onKey(event));
  }

  setEnabled(enabled) {
    for (const button of this.buttons) button.disabled = !enabled;
    if (this.finishButton) this.finishButton.disabled = !enabled;
    this.enabled = enabled;
  }

  #onKey(event) {
    if (event.repeat || event.altKey || event.ctrlKey || event.metaKey) return;
    const key = event.key.toLowerCase();
    if (key === this.keys.reward) {
      event.preventDefault();
      this.#press(1, 'key');
    } else if (key === this.keys.punish) {
      event.preventDefault();
      this.#press(-1, 'key');
    } else if (this.keys.finish && key === this.keys.finish && this.finishButton) {
      event.preventDefault();
      this.#finish();
    }
  }

  #finish() {
    if (!this.enabled) return;
    this.setEnabled(false);
    this.onFinish();
  }

  #press(value, input) {
    const t = performance.now();
    if (!this.enabled) return;
    if (!this.onPress({ value, input, t })) return;
    const word = value > 0 ? this.labels.reward_sent : this.labels.punish_sent;
    this.confirm.textContent = `${value > 0 ? '\u2714' : '\u2716'} ${word}`;
    this.confirm.className = `confirm ${value > 0 ? 'reward' : 'punish'}`;
    clearTimeout(this.#confirmTimer);
    this.#confirmTimer = setTimeout(() => {
      this.confirm.textContent = '';
      this.confirm.className = 'confirm';
    }, CONFIRM_MS);
  }
}
