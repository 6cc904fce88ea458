// The claims of an LTI 1.3 launch, one zod schema per claim group, each citing the section it implements. The
// id_token is verified (signature, iss, aud, exp, nonce) before these run; they check what the message says.
// Unknown claims pass through untouched: platforms add their own (Canvas, Moodle) and the spec allows it.
import { DISPLAY_NAME_MAX, hasUnstorableCharacter, truncateText } from "@volumevisual/quiz-schema";
import { z } from "zod";

export const CLAIM = {
  messageType: "https://purl.imsglobal.org/spec/lti/claim/message_type",
  version: "https://purl.imsglobal.org/spec/lti/claim/version",
  deploymentId: "https://purl.imsglobal.org/spec/lti/claim/deployment_id",
  targetLinkUri: "https://purl.imsglobal.org/spec/lti/claim/target_link_uri",
  resourceLink: "https://purl.imsglobal.org/spec/lti/claim/resource_link",
  roles: "https://purl.imsglobal.org/spec/lti/claim/roles",
  context: "https://purl.imsglobal.org/spec/lti/claim/context",
  toolPlatform: "https://purl.imsglobal.org/spec/lti/claim/tool_platform",
  launchPresentation: "https://purl.imsglobal.org/spec/lti/claim/launch_presentation",
  custom: "https://purl.imsglobal.org/spec/lti/claim/custom",
  deepLinkingSettings: "https://purl.imsglobal.org/spec/lti-dl/claim/deep_linking_settings",
  ags: "https://purl.imsglobal.org/spec/lti-ags/claim/endpoint",
  nrps: "https://purl.imsglobal.org/spec/lti-nrps/claim/namesroleservice",
  groups: "https://purl.imsglobal.org/spec/lti-gs/claim/groupsservice",
} as const;

export const MESSAGE_TYPES = ["LtiResourceLinkRequest", "LtiDeepLinkingRequest"] as const;
export type MessageType = (typeof MESSAGE_TYPES)[number];

/** Why a launch was refused: a stable code for logs and tests, and a sentence for the person who launched. */
export class LaunchError extends Error {
  override name = "LaunchError";
  constructor(
    readonly code: LaunchErrorCode,
    message: string,
    /** What the person (or their LMS administrator) can do about it. */
    readonly advice = "",
    readonly status = 400,
  ) {
    super(message);
  }
}

export type LaunchErrorCode =
  | "not_a_jwt"
  | "unsupported_alg"
  | "missing_kid"
  | "unknown_kid"
  | "bad_signature"
  | "jwks_unavailable"
  | "unknown_platform"
  | "wrong_issuer"
  | "wrong_audience"
  | "wrong_azp"
  | "expired"
  | "issued_in_future"
  | "missing_nonce"
  | "wrong_nonce"
  | "replayed"
  | "missing_state"
  | "unknown_state"
  | "state_not_bound"
  | "target_link_uri_mismatch"
  | "invalid_claims"
  | "wrong_version"
  | "unknown_message_type"
  | "missing_deployment"
  | "unknown_deployment"
  | "missing_sub"
  | "missing_roles"
  | "missing_resource_link"
  | "missing_context"
  | "missing_deep_linking_settings"
  | "not_instructor"
  | "unknown_content"
  | "invalid_login";

/** Security Framework 5.1.2 (ID Token): the OIDC claims every platform-originating message carries. */
export const IdTokenSchema = z.object({
  iss: z.string().min(1),
  aud: z.union([z.string().min(1), z.array(z.string().min(1)).min(1)]),
  azp: z.string().optional(),
  exp: z.number(),
  iat: z.number(),
  nonce: z.string().min(1),
  /** OIDC Core 2 / LTI core 5.3.6: the user id, stable per issuer; parseLaunchClaims requires it (we need a person). */
  sub: z.string().max(255).optional(),
});

/** LTI core 1.3, 5.3.1 (message type), 5.3.2 (version) and 5.3.3 (deployment id). */
export const MessageHeaderSchema = z.object({
  [CLAIM.messageType]: z.string(),
  [CLAIM.version]: z.string(),
  [CLAIM.deploymentId]: z.string().min(1).max(255),
});

/**
 * LTI core 1.3, 5.3.7 (roles): an array of role URIs, possibly empty or [""] for a user the platform will not
 * describe. Short names ("Instructor") are the deprecated context roles of appendix A.2.
 */
export const RolesSchema = z.object({ [CLAIM.roles]: z.array(z.string()) });

/** LTI core 1.3, 5.3.6 (user identity claims): OIDC standard claims, all optional (privacy settings). */
export const UserClaimsSchema = z.object({
  name: z.string().optional(),
  given_name: z.string().optional(),
  family_name: z.string().optional(),
  middle_name: z.string().optional(),
  // RFC 5321 4.5.3.1.3: no address is longer; a longer value is no address to keep.
  email: z.string().max(254).optional().catch(undefined),
  locale: z.string().optional(),
});

/** Titles and labels are shown, not parsed: a longer one is cut to this. */
const TITLE_MAX = 200;
const title = z.string().transform((s) => truncateText(s, TITLE_MAX));

/** LTI core 1.3, 5.3.5 (resource link claim): `id` is required, stable and unique within the deployment. */
export const ResourceLinkClaimSchema = z.object({
  id: z.string().min(1).max(255),
  title: title.optional(),
  description: z.string().optional(),
});

/** LTI core 1.3, 5.4.1 (context claim): optional in the spec, required by us (a placement lives in a course). */
export const ContextClaimSchema = z.object({
  id: z.string().min(1).max(255),
  label: title.optional(),
  title: title.optional(),
  type: z.array(z.string()).optional(),
});

/** LTI core 1.3, 5.4.2 (platform instance claim). */
export const ToolPlatformClaimSchema = z.object({
  guid: z.string().optional(),
  name: z.string().optional(),
  product_family_code: z.string().optional(),
  url: z.string().optional(),
});

/** LTI core 1.3, 5.4.4 (launch presentation claim). */
export const LaunchPresentationSchema = z.object({
  document_target: z.string().optional(),
  return_url: z.string().optional(),
  locale: z.string().optional(),
  height: z.number().optional(),
  width: z.number().optional(),
});

/** LTI core 1.3, 5.4.6 (custom properties): a map of strings (some platforms send numbers; we read strings). */
export const CustomClaimSchema = z.record(z.string(), z.unknown());

/** Deep Linking 2.0, 4.4.1 (deep linking settings claim). */
export const DeepLinkingSettingsSchema = z.object({
  deep_link_return_url: z.url(),
  accept_types: z.array(z.string()).min(1),
  accept_presentation_document_targets: z.array(z.string()).default([]),
  accept_media_types: z.string().optional(),
  accept_multiple: z.boolean().optional(),
  accept_lineitem: z.boolean().optional(),
  auto_create: z.boolean().optional(),
  title: z.string().optional(),
  text: z.string().optional(),
  data: z.string().optional(),
});
export type DeepLinkingSettings = z.infer<typeof DeepLinkingSettingsSchema>;

/** Assignment and Grade Services 2.0, 3.1 (the endpoint claim): scopes, the line item container, maybe one item. */
export const AgsClaimSchema = z.object({
  scope: z.array(z.string()).default([]),
  lineitems: z.url().optional(),
  lineitem: z.url().optional(),
});
export type AgsClaim = z.infer<typeof AgsClaimSchema>;

/** Names and Role Provisioning Services 2.0, 3.6.1 (the service claim). */
export const NrpsClaimSchema = z.object({
  context_memberships_url: z.url(),
  service_versions: z.array(z.string()).default(["2.0"]),
});
export type NrpsClaim = z.infer<typeof NrpsClaimSchema>;

/**
 * Course Groups Service 1.0, the groupsservice claim: the context groups endpoint, the group sets endpoint when the
 * platform has sets, and the scopes the tool may ask for.
 */
export const GroupsClaimSchema = z.object({
  scope: z.array(z.string()).default([]),
  context_groups_url: z.url(),
  context_group_sets_url: z.url().optional(),
  service_versions: z.array(z.string()).default(["1.0"]),
});
export type GroupsClaim = z.infer<typeof GroupsClaimSchema>;

/** A launch as the rest of the tool sees it, every claim checked. */
export interface Launch {
  messageType: MessageType;
  issuer: string;
  clientId: string;
  deploymentId: string;
  subject: string;
  roles: string[];
  user: z.infer<typeof UserClaimsSchema>;
  context: z.infer<typeof ContextClaimSchema>;
  resourceLink: z.infer<typeof ResourceLinkClaimSchema> | null;
  targetLinkUri: string | null;
  custom: Record<string, string>;
  deepLinking: DeepLinkingSettings | null;
  ags: AgsClaim | null;
  nrps: NrpsClaim | null;
  groups: GroupsClaim | null;
  toolPlatform: z.infer<typeof ToolPlatformClaimSchema> | null;
  launchPresentation: z.infer<typeof LaunchPresentationSchema> | null;
}

function claim<T extends z.ZodType>(
  schema: T,
  value: unknown,
  what: string,
  code: LaunchErrorCode = "invalid_claims",
): z.output<T> {
  const r = schema.safeParse(value);
  if (!r.success) {
    const issue = r.error.issues[0];
    const where = issue && issue.path.length > 0 ? ` (${issue.path.map(String).join(".")})` : "";
    throw new LaunchError(code, `The launch's ${what} claim is malformed${where}: ${issue?.message ?? "invalid"}.`);
  }
  return r.data;
}

/** An optional claim group: absent is fine, present but malformed is ignored rather than fatal for services. */
function optional<T extends z.ZodType>(schema: T, value: unknown): z.output<T> | null {
  if (value === undefined || value === null) return null;
  const r = schema.safeParse(value);
  return r.success ? r.data : null;
}

/**
 * Checks the LTI claims of a verified id_token (LTI core 1.3 section 5, Deep Linking 2.0 section 4.4) and returns
 * the launch. Every refusal is a LaunchError naming the claim.
 */
export function parseLaunchClaims(payload: Record<string, unknown>, clientId: string): Launch {
  const unstorable = unstorablePath(payload, []);
  if (unstorable)
    throw new LaunchError(
      "invalid_claims",
      `The launch's ${unstorable} claim contains a character VolumeVisual cannot store (a NUL or an unpaired surrogate).`,
      "Ask your LMS administrator to correct it (a name or a title, most likely).",
    );
  const version = payload[CLAIM.version];
  if (version === undefined)
    throw new LaunchError("wrong_version", "The launch does not say which LTI version it is (version claim missing).");
  if (version !== "1.3.0")
    throw new LaunchError(
      "wrong_version",
      `The launch is LTI version ${JSON.stringify(version)}; only 1.3.0 is supported.`,
    );
  const type = payload[CLAIM.messageType];
  if (type === undefined) throw new LaunchError("unknown_message_type", "The launch has no message type claim.");
  if (!(MESSAGE_TYPES as readonly unknown[]).includes(type))
    throw new LaunchError(
      "unknown_message_type",
      `VolumeVisual cannot handle LTI messages of type ${JSON.stringify(type)}.`,
    );
  const messageType = type as MessageType;
  if (payload[CLAIM.deploymentId] === undefined || payload[CLAIM.deploymentId] === "")
    throw new LaunchError("missing_deployment", "The launch has no deployment_id claim.");
  const header = claim(MessageHeaderSchema, payload, "deployment_id");
  const sub = payload["sub"];
  if (typeof sub !== "string" || sub.trim() === "")
    throw new LaunchError(
      "missing_sub",
      "The launch does not say who you are (the sub claim is missing or empty); VolumeVisual needs a user to sign in.",
      "Anonymous launches are not supported: ask your LMS administrator to send the user id.",
    );
  if (payload[CLAIM.roles] === undefined)
    throw new LaunchError("missing_roles", "The launch has no roles claim (LTI core 1.3 section 5.3.7 requires it).");
  const roles = claim(RolesSchema, payload, "roles")
    [CLAIM.roles].map((r) => r.trim())
    .filter((r) => r !== "");
  const contextValue = payload[CLAIM.context];
  if (contextValue === undefined)
    throw new LaunchError(
      "missing_context",
      "The launch does not come from a course (no context claim), and VolumeVisual activities live in a course.",
      "Add VolumeVisual inside a course, not on a user or account page.",
    );
  const context = claim(ContextClaimSchema, contextValue, "context");
  let resourceLink: Launch["resourceLink"] = null;
  let deepLinking: DeepLinkingSettings | null = null;
  if (messageType === "LtiResourceLinkRequest") {
    const rl = payload[CLAIM.resourceLink];
    if (rl === undefined || (typeof rl === "object" && rl !== null && !("id" in rl)))
      throw new LaunchError(
        "missing_resource_link",
        "The launch has no resource link id (LTI core 1.3 section 5.3.5).",
      );
    resourceLink = claim(ResourceLinkClaimSchema, rl, "resource_link", "missing_resource_link");
  } else {
    const dl = payload[CLAIM.deepLinkingSettings];
    if (dl === undefined)
      throw new LaunchError(
        "missing_deep_linking_settings",
        "The deep linking request has no deep_linking_settings claim.",
      );
    deepLinking = claim(DeepLinkingSettingsSchema, dl, "deep_linking_settings", "missing_deep_linking_settings");
  }
  const target = payload[CLAIM.targetLinkUri];
  const custom = optional(CustomClaimSchema, payload[CLAIM.custom]) ?? {};
  return {
    messageType,
    issuer: String(payload["iss"]),
    clientId,
    deploymentId: header[CLAIM.deploymentId],
    subject: sub,
    roles,
    user: optional(UserClaimsSchema, payload) ?? {},
    context,
    resourceLink,
    targetLinkUri: typeof target === "string" ? target : null,
    custom: Object.fromEntries(
      Object.entries(custom).flatMap(([k, v]) =>
        typeof v === "string" || typeof v === "number" || typeof v === "boolean" ? [[k, String(v)]] : [],
      ),
    ),
    deepLinking,
    ags: optional(AgsClaimSchema, payload[CLAIM.ags]),
    nrps: optional(NrpsClaimSchema, payload[CLAIM.nrps]),
    groups: optional(GroupsClaimSchema, payload[CLAIM.groups]),
    toolPlatform: optional(ToolPlatformClaimSchema, payload[CLAIM.toolPlatform]),
    launchPresentation: optional(LaunchPresentationSchema, payload[CLAIM.launchPresentation]),
  };
}

/** The first string in a token's payload (a claim or a key) that Postgres cannot store, as a claim path. */
function unstorablePath(value: unknown, path: string[]): string | null {
  const name = () =>
    path.length > 0 ? path.map((p) => p.replace(/^https:\/\/purl\.imsglobal\.org\/spec\//, "")).join(".") : "payload";
  if (typeof value === "string") return hasUnstorableCharacter(value) ? name() : null;
  if (Array.isArray(value)) {
    for (const [i, v] of value.entries()) {
      const found = unstorablePath(v, [...path, String(i)]);
      if (found) return found;
    }
  } else if (value !== null && typeof value === "object") {
    for (const [k, v] of Object.entries(value)) {
      const found = hasUnstorableCharacter(k) ? name() : unstorablePath(v, [...path, k]);
      if (found) return found;
    }
  }
  return null;
}

/**
 * A display name from whatever the privacy settings let through (LTI core 1.3 section 5.3.6), at most as long as the
 * development sign-in allows: a longer name from the LMS is cut rather than refused, so nobody is locked out of a
 * course for their name, and no name fills a gradebook page.
 */
export function displayNameOf(user: Launch["user"], subject: string): string {
  return truncateText(fullNameOf(user, subject), DISPLAY_NAME_MAX);
}

function fullNameOf(user: Launch["user"], subject: string): string {
  const full = user.name?.trim();
  if (full) return full;
  const parts = [user.given_name, user.family_name].map((p) => p?.trim()).filter(Boolean);
  if (parts.length > 0) return parts.join(" ");
  if (user.email?.trim()) return user.email.trim();
  return `User ${subject.slice(0, 12)}`;
}
