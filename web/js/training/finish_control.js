// "Finish training" (where the block allows it): a button and, if the study
// names one, a key. Before the block's minimum (steps or seconds, the
// server's `finish_available`) the button shows it is not available yet;
// pressing it then still tells the server, which records the early attempt
// and refuses it, and the page says from when finishing is possible. Once
// available, a press asks for confirmation in a modal dialog (Enter or the
// buttons; Escape keeps training) while the block is paused, so no step
// passes unjudged; confirming ends the block.
export const FINISH_ICON = '\u25A0'; // a stop square, in every common font

export class FinishControl {
  constructor({ area, button, dialog, note, confirmation, key, labels, onAttempt, onFinish, onDialog }) {
    this.button = button;
    this.dialog = dialog;
    this.note = note;
    this.confirmation = confirmation;
    this.key = key;
    this.labels = labels;
    this.onAttempt = onAttempt; // a press before the minimum (sent, recorded, refused)
    this.onFinish = onFinish;   // the confirmed press
    this.onDialog = onDialog;   // (open): the dialog opened, or closed without finishing
    this.enabled = false;
    this.available = false;
    this.done = false;
    this.lockedText = '';
    button.addEventListener('click', () => this.#press());
    area.addEventListener('keydown', (event) => {
      if (!this.key || event.repeat || event.altKey || event.ctrlKey || event.metaKey) return;
      if (event.key.toLowerCase() !== this.key || dialog.dialog.open) return;
      event.preventDefault();
      this.#press();
    });
    dialog.title.textContent = labels.finish_title;
    dialog.text.textContent = labels.finish_question;
    dialog.confirm.textContent = labels.finish_confirm;
    dialog.cancel.textContent = labels.finish_cancel;
    dialog.confirm.addEventListener('click', () => this.#close(true));
    dialog.cancel.addEventListener('click', () => this.#close(false));
    dialog.dialog.addEventListener('cancel', (event) => { // Escape
      event.preventDefault();
      this.#close(false);
    });
  }

  setEnabled(enabled) {
    this.enabled = enabled && !this.done;
    this.button.disabled = !this.enabled;
  }

  // Whether the block's minimum is met (the server says so with each step);
  // `lockedText` says from when it will be.
  setAvailable(available, lockedText) {
    this.available = available;
    this.lockedText = lockedText ?? '';
    this.button.setAttribute('aria-disabled', available ? 'false' : 'true');
    this.button.classList.toggle('locked', !available);
    if (!this.done) this.note.textContent = available ? '' : this.lockedText;
  }

  // The server refused a finish (before its minimum).
  refused(text) {
    this.done = false;
    this.setEnabled(true);
    this.note.textContent = text || this.lockedText;
  }

  #press() {
    if (!this.enabled || this.dialog.dialog.open) return;
    if (!this.available) {
      this.onAttempt(performance.now());
      this.note.textContent = this.lockedText;
      return;
    }
    this.onDialog(true);
    this.dialog.dialog.showModal();
    this.dialog.confirm.focus();
  }

  #close(confirmed) {
    if (!this.dialog.dialog.open) return;
    this.dialog.dialog.close();
    // Cancelled: the block goes on. Confirmed: it ends from its paused state.
    if (!confirmed) {
      this.onDialog(false);
      return;
    }
    this.done = true;
    this.setEnabled(false);
    this.onFinish(performance.now());
    this.confirmation.show(FINISH_ICON, this.labels.finish_sent, 'finish');
  }
}
