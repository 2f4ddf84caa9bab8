// Confirms a press for about 300 ms with an icon and a word (never colour
// alone) in a role="status" line whose height is reserved, so the message
// never moves the layout.
const CONFIRM_MS = 300;

export class PressConfirmation {
  #timer = null;

  constructor(element) {
    this.element = element;
  }

  // kind: a class for the colour ('reward', 'punish', 'suggest', 'finish').
  show(icon, word, kind) {
    this.element.textContent = `${icon} ${word}`;
    this.element.className = `confirm ${kind}`;
    clearTimeout(this.#timer);
    this.#timer = setTimeout(() => {
      this.element.textContent = '';
      this.element.className = 'confirm';
    }, CONFIRM_MS);
  }
}
