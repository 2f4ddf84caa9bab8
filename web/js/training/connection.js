// One training session's WebSocket, kept alive across drops: it reconnects
// with a growing delay while the server may still resume the session, and
// every client event that changes the record (feedback, suggestions, finish) stays
// pending until the server acknowledges it (only after it is committed), so
// after a reconnect the unacknowledged ones are sent again. The server
// deduplicates them by (session, seq).
import { message, parseServerMessage } from './protocol.js';

const RESEND_AFTER_MS = 3000;
const RECONNECT_DELAYS_MS = [250, 500, 1000, 2000, 4000];

export class Connection extends EventTarget {
  #socket = null;
  #nextSeq = 0;
  #pending = new Map(); // seq -> { m: the message, sentAt }
  #resendTimer = null;
  #attempt = 0;
  #finished = false;
  acknowledged = 0;

  constructor(url) {
    super();
    this.url = url;
  }

  open() {
    const socket = new WebSocket(this.url);
    this.#socket = socket;
    socket.addEventListener('open', () => this.#emit('open', {}));
    socket.addEventListener('close', (event) => {
      clearInterval(this.#resendTimer);
      this.#emit('close', { code: event.code, reason: event.reason });
      // 1000: the block ended; 4xxx: the server refused for good (no
      // assignment, the session was abandoned); 1008: a rate limit: do not
      // retry those. 1013 (reconnecting too fast) is retried, later.
      if (!this.#finished && event.code !== 1000 && event.code < 4000 && event.code !== 1008) {
        const delay = RECONNECT_DELAYS_MS[Math.min(this.#attempt, RECONNECT_DELAYS_MS.length - 1)];
        this.#attempt += 1;
        this.#emit('reconnecting', { delay });
        setTimeout(() => this.open(), delay);
      }
    });
    socket.addEventListener('message', (event) => this.#onMessage(event.data));
    this.#resendTimer = setInterval(() => this.#resendOverdue(), RESEND_AFTER_MS / 2);
  }

  close() {
    this.#finished = true;
    if (this.#socket) this.#socket.close(1000, 'done');
  }

  // An event the server must store: sent until acknowledged.
  sendReliable(type, body) {
    const seq = this.#nextSeq++;
    const m = message(type, { seq, ...body });
    this.#pending.set(seq, { m, sentAt: performance.now() });
    this.#send(m);
    return seq;
  }

  // Timing and state events (render acks, pongs, pause/resume): best effort.
  sendPlain(type, body) {
    this.#send(message(type, body));
  }

  get pendingCount() {
    return this.#pending.size;
  }

  // After a (re)connect the server's welcome says which seq it expects next
  // (the highest it stored + 1); everything pending is sent again.
  resendAll(nextSeqAtServer) {
    if (Number.isInteger(nextSeqAtServer) && nextSeqAtServer > this.#nextSeq) {
      this.#nextSeq = nextSeqAtServer; // a reload: never reuse a stored seq
    }
    for (const entry of this.#pending.values()) {
      entry.sentAt = performance.now();
      this.#send(entry.m);
    }
  }

  #send(m) {
    if (this.#socket && this.#socket.readyState === WebSocket.OPEN) {
      this.#socket.send(JSON.stringify(m));
    }
  }

  #resendOverdue() {
    const now = performance.now();
    for (const entry of this.#pending.values()) {
      if (now - entry.sentAt >= RESEND_AFTER_MS) {
        entry.sentAt = now;
        this.#send(entry.m);
      }
    }
  }

  #onMessage(text) {
    const m = parseServerMessage(text);
    if (m === null) return;
    if (m.type === 'ack' && this.#pending.delete(m.seq)) {
      this.acknowledged += 1;
    }
    // The back-off starts again only once the server took the connection
    // (its welcome), not when the socket opened: a refusal (1013, too fast)
    // comes after the open, and must make the page wait longer.
    if (m.type === 'welcome') this.#attempt = 0;
    if (m.type === 'ping') {
      // Answer at once with our clock: the server estimates offset and RTT.
      this.sendPlain('pong', { id: m.id, t: performance.now() });
    }
    if (m.type === 'ended') this.#finished = true;
    this.#emit(m.type, m);
  }

  #emit(type, detail) {
    this.dispatchEvent(new CustomEvent(type, { detail }));
  }
}
