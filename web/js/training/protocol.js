// The WebSocket protocol, version 1 (docs/PROTOCOL.md).
export const PROTOCOL_VERSION = 1;

// Relative to the page, so a server behind a path prefix (/s/<study>/) is
// reached through it.
export function socketUrl(location) {
  const url = new URL('ws', location.href);
  url.protocol = location.protocol === 'https:' ? 'wss:' : 'ws:';
  url.search = '';
  url.hash = '';
  return url.href;
}

export function message(type, body) {
  return { v: PROTOCOL_VERSION, type, ...body };
}

export function feedbackMessage({ seq, step, value, input, t }) {
  return message('feedback', { seq, step, value, input, t });
}

// Parses a server message; returns null for anything that is not a v1 object.
export function parseServerMessage(text) {
  let parsed;
  try {
    parsed = JSON.parse(text);
  } catch {
    return null;
  }
  if (parsed === null || typeof parsed !== 'object' || parsed.v !== PROTOCOL_VERSION ||
      typeof parsed.type !== 'string') {
    return null;
  }
  return parsed;
}
