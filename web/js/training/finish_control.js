// "Finish training" (where the block allows it): a button and, if the
// study names one, a key. One press ends the block; the control then stays
// disabled while the server commits the outcome.
export const FINISH_ICON = '\u25A0'; // a stop square, in every common font

export class FinishControl {
  constructor({ area, button, confirmation, key, labels, onFinish }) {
    this.button = button;
    this.confirmation = confirmation;
    this.key = key;
    this.labels = labels;
    this.onFinish = onFinish;
    this.enabled = false;
    this.done = false;
    button.addEventListener('click', () => this.#finish());
    area.addEventListener('keydown', (event) => {
      if (!this.key || event.repeat || event.altKey || event.ctrlKey || event.metaKey) return;
      if (event.key.toLowerCase() !== this.key) return;
      event.preventDefault();
      this.#finish();
    });
  }

  setEnabled(enabled) {
    this.enabled = enabled && !this.done;
    this.button.disabled = !this.enabled;
  }

  #finish() {
    if (!this.enabled) return;
    this.done = true;
    this.setEnabled(false);
    this.onFinish(performance.now());
    this.confirmation.show(FINISH_ICON, this.labels.finish_sent, 'finish');
  }
}
