// Action suggestion (Raza et al.'s SfAA): the arrow keys and four on-screen
// arrow buttons name the action the agent should take from the state on
// screen. Like Reward/Punish: keys count only while the training area has
// focus, a held key is one press, each press is confirmed with an icon and
// a word.
export const ACTIONS = [
  { action: 'north', key: 'ArrowUp', icon: '\u2191', label: 'up' },
  { action: 'west', key: 'ArrowLeft', icon: '\u2190', label: 'left' },
  { action: 'south', key: 'ArrowDown', icon: '\u2193', label: 'down' },
  { action: 'east', key: 'ArrowRight', icon: '\u2192', label: 'right' },
];

export class ActionControls {
  constructor({ area, buttons, confirmation, labels, onSuggest }) {
    this.confirmation = confirmation;
    this.labels = labels;
    this.onSuggest = onSuggest;
    this.buttons = buttons; // action -> button
    this.enabled = false;
    for (const entry of ACTIONS) {
      buttons[entry.action].addEventListener('click', () => this.#suggest(entry, 'button'));
    }
    area.addEventListener('keydown', (event) => this.#onKey(event));
  }

  setEnabled(enabled) {
    for (const button of Object.values(this.buttons)) button.disabled = !enabled;
    this.enabled = enabled;
  }

  #onKey(event) {
    if (event.altKey || event.ctrlKey || event.metaKey || event.shiftKey) return;
    const entry = ACTIONS.find((a) => a.key === event.key);
    if (!entry) return;
    event.preventDefault(); // arrows would scroll the page
    if (event.repeat) return;
    this.#suggest(entry, 'key');
  }

  #suggest(entry, input) {
    const t = performance.now();
    if (!this.enabled) return;
    if (!this.onSuggest({ action: entry.action, input, t })) return;
    const word = this.labels.suggestion_sent.replace('{action}', this.labels[entry.label]);
    this.confirmation.show(entry.icon, word, 'suggest');
  }
}
