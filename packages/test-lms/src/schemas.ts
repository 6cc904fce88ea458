// What the test LMS demands of the tool, from the specs (not from the tool's code): the dynamic registration
// request, the client assertion, line items, scores and the deep-linking response.
import { z } from "zod";

const url = z
  .string()
  .refine((s) => URL.canParse(s) && /^https?:$/.test(new URL(s).protocol), "must be an http(s) URL");

/** LTI Dynamic Registration 1.0, section 3.3-3.4. */
export const RegistrationRequestSchema = z.object({
  application_type: z.literal("web"),
  response_types: z.array(z.string()).refine((a) => a.includes("id_token"), "must include id_token"),
  grant_types: z
    .array(z.string())
    .refine(
      (a) => a.includes("implicit") && a.includes("client_credentials"),
      "must include implicit and client_credentials",
    ),
  initiate_login_uri: url,
  redirect_uris: z.array(url).min(1),
  client_name: z.string().min(1),
  jwks_uri: url,
  token_endpoint_auth_method: z.literal("private_key_jwt"),
  scope: z.string(),
  "https://purl.imsglobal.org/spec/lti-tool-configuration": z.object({
    domain: z.string().min(1),
    target_link_uri: url,
    description: z.string().optional(),
    claims: z.array(z.string()).optional(),
    messages: z
      .array(z.object({ type: z.string(), target_link_uri: url.optional(), label: z.string().optional() }))
      .default([]),
  }),
});

/** Security Framework 4.1.1: the token request of the client credentials grant. */
export const TokenRequestSchema = z.object({
  grant_type: z.literal("client_credentials"),
  client_assertion_type: z.literal("urn:ietf:params:oauth:client-assertion-type:jwt-bearer"),
  client_assertion: z.string().min(1),
  scope: z.string().min(1),
});

/** AGS 2.0 section 3.2 (a new line item). */
export const LineItemPostSchema = z.object({
  scoreMaximum: z.number().positive(),
  label: z.string().min(1),
  resourceId: z.string().optional(),
  resourceLinkId: z.string().optional(),
  tag: z.string().optional(),
  startDateTime: z.string().optional(),
  endDateTime: z.string().optional(),
});

/** AGS 2.0 section 3.4 (score publish service). */
export const ScorePostSchema = z
  .object({
    userId: z.string().min(1),
    scoreGiven: z.number().min(0).optional(),
    scoreMaximum: z.number().positive().optional(),
    comment: z.string().optional(),
    timestamp: z.iso.datetime({ offset: true }),
    activityProgress: z.enum(["Initialized", "Started", "InProgress", "Submitted", "Completed"]),
    gradingProgress: z.enum(["FullyGraded", "Pending", "PendingManual", "Failed", "NotReady"]),
  })
  .refine((s) => s.scoreGiven === undefined || s.scoreMaximum !== undefined, "scoreMaximum must come with scoreGiven");

/** Deep Linking 2.0 section 4.5 (the response message) and 3.2 (ltiResourceLink). */
export const DeepLinkingResponseSchema = z.object({
  "https://purl.imsglobal.org/spec/lti/claim/message_type": z.literal("LtiDeepLinkingResponse"),
  "https://purl.imsglobal.org/spec/lti/claim/version": z.literal("1.3.0"),
  "https://purl.imsglobal.org/spec/lti/claim/deployment_id": z.string(),
  nonce: z.string().min(1),
  "https://purl.imsglobal.org/spec/lti-dl/claim/data": z.string().optional(),
  "https://purl.imsglobal.org/spec/lti-dl/claim/content_items": z.array(
    z.object({
      type: z.string(),
      title: z.string().optional(),
      text: z.string().optional(),
      url: url.optional(),
      custom: z.record(z.string(), z.string()).optional(),
      lineItem: z
        .object({
          scoreMaximum: z.number().positive(),
          label: z.string().optional(),
          resourceId: z.string().optional(),
          tag: z.string().optional(),
        })
        .optional(),
    }),
  ),
});
