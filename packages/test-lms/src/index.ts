// The test LMS: a platform double built from the LTI 1.3 specs (server.ts says what it implements), for the API's
// LTI integration tests (apps/api/src/lti/testing/harness.ts) and the browser tests (e2e/tests/lti/lms.ts).
export { startTestLms, type TestLms } from "./server.ts";
export { ROLE, type LmsCourse, type LmsLink, type LmsScore, type LmsUser, type ToolRegistration } from "./model.ts";
export { signJws, makeKey, type LmsKey } from "./keys.ts";
