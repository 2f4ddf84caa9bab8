// The WebSocket protocol, version 1 (docs/PROTOCOL.md).
export const PROTOCOL_VERSION = 1;

export function socketUrl(location) {
  const scheme = location.protocol === 'https:' ? 'wss:' : 'ws:';
  return `${scheme}//${location.host}/ws`;
}

export function feedbackMessage({ seq, step, value, input, t }) {
  return { v: PROTOCOL_VERSION, type: 'feedback', seq, step, value, input, t };
}

// Parses a server message; returns null for anything that is not a v1 object.
export function parseServerMessage(text) {
  let message;
  try {
    message = JSON.parse(text);
  } catch {
    return null;
  }
  if (message === null || typeof message !== 'object' || message.v !== PROTOCOL_VERSION ||
      typeof message.type !== 'string') {
    return null;
  }
  return message;
}
