// Pauses the block when the participant's presses could not reach it: the
// tab is hidden, the window loses focus, or focus leaves the training area
// (a click elsewhere on the page, Tab past the controls). The keys work
// only while the area has focus (WCAG 2.1.4), so instead of dropping a press
// silently the page stops the dog and says why; "Click to continue" resumes
// it, so the participant decides when the agent moves again. The server logs
// each pause with its reason and duration, and no step advances meanwhile.
export class PauseGuard {
  #stopped = false;
  #held = false;

  constructor({ area, overlay, button, reasonLine, isKey, onPause, onResume }) {
    this.area = area;
    this.overlay = overlay;
    this.button = button;
    this.reasonLine = reasonLine;
    this.isKey = isKey ?? (() => false);
    this.onPause = onPause;
    this.onResume = onResume;
    this.paused = false;
    this.reasons = {};
    document.addEventListener('visibilitychange', () => {
      if (document.visibilityState === 'hidden') this.#pause('hidden');
    });
    window.addEventListener('blur', () => this.#pause('blur'));
    // Focus moved to something outside the area, or to nothing (a click on
    // the page's background): checked once the move is complete.
    area.addEventListener('focusout', (event) => {
      if (event.relatedTarget && area.contains(event.relatedTarget)) return;
      setTimeout(() => this.#checkFocus(event.target), 0);
    });
    document.addEventListener('pointerdown', (event) => {
      if (!area.contains(event.target)) this.#pause('focus');
    }, true);
    // A training key pressed while the area lacks focus is not counted:
    // say so by pausing rather than ignoring it.
    document.addEventListener('keydown', (event) => {
      if (area.contains(event.target) || !this.isKey(event) || isTextField(event.target)) return;
      this.#pause('focus');
    });
    button.addEventListener('click', () => this.#resume());
  }

  setLabels(labels) {
    this.overlay.querySelector('.pause-title').textContent = labels.paused;
    this.button.textContent = labels.continue;
    this.reasons = { hidden: labels.paused_hidden, blur: labels.paused_blur, focus: labels.paused_focus };
  }

  // Pauses at once if the page starts hidden or unfocused.
  check() {
    if (document.visibilityState === 'hidden') this.#pause('hidden');
  }

  // While another part of the page holds the block (the Finish dialog), a
  // focus move into it is no reason to pause.
  hold(on) {
    this.#held = on;
  }

  stop() {
    this.#stopped = true;
    this.overlay.hidden = true;
  }

  #checkFocus(left) {
    if (this.#held || this.#stopped || !document.hasFocus()) return; // a window blur pauses on its own
    const active = document.activeElement;
    if (active && active !== document.body && this.area.contains(active)) return;
    // A focused control that was switched off (a reconnect) drops focus to
    // the page: that is not the participant leaving, so focus comes back.
    if ((!active || active === document.body) && left?.disabled && this.area.contains(left)) {
      this.area.focus();
      return;
    }
    this.#pause('focus');
  }

  #pause(reason) {
    if (this.paused || this.#stopped || (this.#held && reason === 'focus')) return;
    this.paused = true;
    this.overlay.hidden = false;
    this.reasonLine.textContent = this.reasons[reason] ?? '';
    this.button.focus(); // keyboard users continue with Enter or Space
    this.onPause(reason);
  }

  #resume() {
    if (!this.paused || this.#stopped || document.visibilityState === 'hidden') return;
    this.paused = false;
    this.overlay.hidden = true;
    this.onResume();
  }
}

function isTextField(node) {
  return node instanceof HTMLElement && (node.isContentEditable || node.matches('input, textarea, select'));
}
