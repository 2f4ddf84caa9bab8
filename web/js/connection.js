// One WebSocket to the server. Feedback presses stay pending until the server
// acknowledges them (it does so only after they are committed to the
// database); a press that was not acknowledged is sent again.
import { feedbackMessage, parseServerMessage } from './protocol.js';

const RESEND_AFTER_MS = 3000;

export class Connection extends EventTarget {
  #socket = null;
  #nextSeq = 0;
  #pending = new Map(); // seq -> { message, sentAt }
  #resendTimer = null;
  acknowledged = 0;

  constructor(url) {
    super();
    this.url = url;
  }

  open() {
    this.#socket = new WebSocket(this.url);
    this.#socket.addEventListener('open', () => this.#emit('open', {}));
    this.#socket.addEventListener('close', (event) => {
      clearInterval(this.#resendTimer);
      this.#emit('close', { code: event.code, reason: event.reason });
    });
    this.#socket.addEventListener('message', (event) => this.#onMessage(event.data));
    this.#resendTimer = setInterval(() => this.#resendOverdue(), RESEND_AFTER_MS / 2);
  }

  // Sends a reward (+1) or punish (-1) press for the step on screen.
  sendFeedback({ step, value, input, t }) {
    const message = feedbackMessage({ seq: this.#nextSeq++, step, value, input, t });
    this.#pending.set(message.seq, { message, sentAt: performance.now() });
    this.#send(message);
    return message.seq;
  }

  get pendingCount() {
    return this.#pending.size;
  }

  #send(message) {
    if (this.#socket && this.#socket.readyState === WebSocket.OPEN) {
      this.#socket.send(JSON.stringify(message));
    }
  }

  #resendOverdue() {
    const now = performance.now();
    for (const entry of this.#pending.values()) {
      if (now - entry.sentAt >= RESEND_AFTER_MS) {
        entry.sentAt = now;
        this.#send(entry.message);
      }
    }
  }

  #onMessage(text) {
    const message = parseServerMessage(text);
    if (message === null) {
      return;
    }
    if (message.type === 'ack' && this.#pending.delete(message.seq)) {
      this.acknowledged += 1;
    }
    this.#emit(message.type, message);
  }

  #emit(type, detail) {
    this.dispatchEvent(new CustomEvent(type, { detail }));
  }
}
