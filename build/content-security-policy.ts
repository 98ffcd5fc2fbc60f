/**
 * The preview server (and so every browser test) serves the app under the strict policy a
 * course platform may use: scripts only from the same origin, no eval, nothing from elsewhere.
 */
export const CONTENT_SECURITY_POLICY = [
  "default-src 'self'",
  "script-src 'self'",
  // No 'unsafe-inline': style attributes are blocked, so the app styles with classes and the CSSOM.
  "style-src 'self'",
  "img-src 'self' data: blob:",
  "font-src 'self' data:",
  "connect-src 'self'",
  "object-src 'none'",
  "base-uri 'self'",
  'frame-ancestors *',
].join('; ')
