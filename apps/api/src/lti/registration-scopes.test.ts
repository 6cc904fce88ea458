import { describe, expect, it } from "vitest";
import { requestedScopes, type PlatformConfiguration } from "./registration.ts";
import { SCOPES } from "./services/token.ts";
import { canvasConfiguration, TOOL_SCOPES } from "./tool-config.ts";
import type { ToolUrls } from "./tool-url.ts";

const config = (scopes?: string[]) => ({ ...(scopes && { scopes_supported: scopes }) }) as PlatformConfiguration;

describe("the scopes dynamic registration asks for", () => {
  it("asks for the groups service only from a platform that lists it", () => {
    expect(requestedScopes(config([SCOPES.score, SCOPES.memberships, SCOPES.contextGroups]))).toEqual([
      SCOPES.score,
      SCOPES.memberships,
      SCOPES.contextGroups,
    ]);
    expect(requestedScopes(config([SCOPES.score, SCOPES.memberships]))).toEqual([SCOPES.score, SCOPES.memberships]);
    // A platform that lists no scopes is asked for the usual ones, not for a service it may refuse to register.
    expect(requestedScopes(config())).toEqual(TOOL_SCOPES);
    expect(requestedScopes(config())).not.toContain(SCOPES.contextGroups);
  });

  it("leaves the groups scope out of the Canvas developer key", () => {
    const base = "https://tool.example";
    const urls: ToolUrls = {
      base,
      login: `${base}/lti/login`,
      launch: `${base}/lti/launch`,
      jwks: `${base}/lti/jwks`,
      register: `${base}/lti/register`,
      canvasJson: `${base}/lti/canvas.json`,
      moodle: `${base}/lti/moodle`,
      admin: `${base}/lti/admin`,
    };
    expect(canvasConfiguration(urls)["scopes"]).toEqual(TOOL_SCOPES);
    expect(TOOL_SCOPES).not.toContain(SCOPES.contextGroups);
  });
});
