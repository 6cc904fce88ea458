// How the tool describes itself to platforms: the LTI Dynamic Registration request (section 3.3, the
// lti-tool-configuration of section 3.4), the Canvas developer-key JSON, and the values a Moodle administrator
// types in by hand. All from the same URLs and scopes, so the three install paths cannot drift apart.
import type { ToolUrls } from "./tool-url.ts";
import { SCOPES } from "./services/token.ts";

export const TOOL_NAME = "VolumeVisual";
export const TOOL_DESCRIPTION =
  "Explore real volumes with direct volume rendering and isosurfaces side by side, and take quizzes whose answers are rendering settings.";

/** The service scopes the tool asks for: line items and scores (AGS 2.0) and the roster (NRPS 2.0). */
export const TOOL_SCOPES = [
  SCOPES.lineItem,
  SCOPES.lineItemReadonly,
  SCOPES.resultReadonly,
  SCOPES.score,
  SCOPES.memberships,
];

/**
 * Scopes asked for only from a platform that lists them in `scopes_supported`: the Course Groups Service (for the
 * statistics' LMS groupings, lti/groups.ts), which few platforms offer; the Canvas key and the Moodle page leave it
 * out, as those platforms do not have it.
 */
export const OPTIONAL_TOOL_SCOPES = [SCOPES.contextGroups];

/** The identity claims the tool wants (names for gradebooks and rosters, email to tell namesakes apart). */
export const TOOL_CLAIMS = ["iss", "sub", "name", "given_name", "family_name", "email"];

/** LTI Dynamic Registration 1.0, sections 3.3-3.4: the client registration request body. */
export function registrationRequest(urls: ToolUrls, productFamily: string): Record<string, unknown> {
  const canvas = productFamily === "canvas";
  return {
    application_type: "web",
    response_types: ["id_token"],
    grant_types: ["implicit", "client_credentials"],
    initiate_login_uri: urls.login,
    redirect_uris: [urls.launch],
    client_name: TOOL_NAME,
    jwks_uri: urls.jwks,
    token_endpoint_auth_method: "private_key_jwt",
    scope: TOOL_SCOPES.join(" "),
    "https://purl.imsglobal.org/spec/lti-tool-configuration": {
      domain: new URL(urls.base).host,
      description: TOOL_DESCRIPTION,
      target_link_uri: urls.launch,
      claims: TOOL_CLAIMS,
      messages: [
        {
          type: "LtiDeepLinkingRequest",
          target_link_uri: urls.launch,
          label: "Add VolumeVisual",
          ...(canvas && { placements: ["assignment_selection", "link_selection"] }),
        },
      ],
      ...(canvas && { "https://canvas.instructure.com/lti/privacy_level": "public" }),
    },
  };
}

/** Canvas developer-key JSON (Canvas "Configuring LTI Advantage Tools": anatomy of a JSON configuration). */
export function canvasConfiguration(urls: ToolUrls): Record<string, unknown> {
  const placement = (placement: string, text: string) => ({
    placement,
    message_type: "LtiDeepLinkingRequest",
    target_link_uri: urls.launch,
    text,
    selection_width: 900,
    selection_height: 700,
  });
  return {
    title: TOOL_NAME,
    description: TOOL_DESCRIPTION,
    oidc_initiation_url: urls.login,
    target_link_uri: urls.launch,
    scopes: TOOL_SCOPES,
    extensions: [
      {
        domain: new URL(urls.base).host,
        tool_id: "volumevisual",
        platform: "canvas.instructure.com",
        privacy_level: "public",
        settings: {
          text: TOOL_NAME,
          placements: [
            placement("assignment_selection", "VolumeVisual quiz"),
            placement("link_selection", "VolumeVisual activity"),
          ],
        },
      },
    ],
    public_jwk_url: urls.jwks,
    custom_fields: {},
  };
}

export interface SetupValue {
  label: string;
  value: string;
  note?: string;
}

/** Moodle 4.x, Site administration > Plugins > External tool > Manage tools > configure a tool manually. */
export function moodleValues(urls: ToolUrls): SetupValue[] {
  return [
    { label: "Tool name", value: TOOL_NAME },
    { label: "Tool URL", value: urls.launch },
    { label: "LTI version", value: "LTI 1.3" },
    { label: "Public key type", value: "Keyset URL" },
    { label: "Public keyset", value: urls.jwks },
    { label: "Initiate login URL", value: urls.login },
    { label: "Redirection URI(s)", value: urls.launch },
    { label: "Default launch container", value: "Embed, without blocks", note: "or New window" },
    { label: "Supports Deep Linking (Content-Item Message)", value: "Yes (ticked)" },
    { label: "Content Selection URL", value: urls.launch },
    { label: "IMS LTI Assignment and Grade Services", value: "Use this service for grade sync and column management" },
    {
      label: "IMS LTI Names and Role Provisioning",
      value: "Use this service to retrieve members' information as per privacy settings",
    },
    { label: "Share launcher's name with tool", value: "Always" },
    { label: "Share launcher's email with tool", value: "Always" },
    { label: "Accept grades from the tool", value: "Delegate to teacher", note: "or Always" },
  ];
}

/** Where Moodle publishes what the tool must store (Moodle's "Tool configuration details", by site URL). */
export function moodlePlatformUrls(siteUrl: string): {
  issuer: string;
  authUrl: string;
  tokenUrl: string;
  jwksUrl: string;
} {
  const base = siteUrl.replace(/\/+$/, "");
  return {
    issuer: base,
    authUrl: `${base}/mod/lti/auth.php`,
    tokenUrl: `${base}/mod/lti/token.php`,
    jwksUrl: `${base}/mod/lti/certs.php`,
  };
}
