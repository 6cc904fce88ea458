// LTI Dynamic Registration 1.0: the platform opens /lti/register with `openid_configuration` and
// `registration_token` (section 3.3); the tool reads the platform's OpenID configuration (section 3.5, checking that
// its issuer belongs to the configuration URL's host), posts its client registration (section 3.6) with the token,
// stores the platform and deployment it gets back, and tells the platform window to close (section 3.7). Both URLs
// come from whoever opened the page, so both are fetched through safe-fetch.ts (public addresses, https in
// production, bounded in time and size).
import { z } from "zod";
import type { Config } from "../config.ts";
import type { Db } from "../db/client.ts";
import { PlatformError, savePlatform, type PlatformView } from "./platforms.ts";
import { guardedFetch, UnsafeFetchError, type FetchPolicy, type GuardedResponse } from "./safe-fetch.ts";
import { safeJson } from "./services/token.ts";
import { OPTIONAL_TOOL_SCOPES, registrationRequest, TOOL_SCOPES } from "./tool-config.ts";
import type { ToolUrls } from "./tool-url.ts";

/** A platform's configuration and its registration reply are a few kilobytes; real ones answer in about a second. */
const TIMEOUT_MS = 5_000;
const MAX_BYTES = 256 * 1024;

/** What registration may fetch under this configuration. */
export function registrationFetchPolicy(config: Pick<Config, "NODE_ENV" | "LTI_ALLOW_PRIVATE_URLS">): FetchPolicy {
  return {
    allowPrivate: config.LTI_ALLOW_PRIVATE_URLS === "on",
    allowHttp: config.NODE_ENV !== "production",
    timeoutMs: TIMEOUT_MS,
    maxBytes: MAX_BYTES,
  };
}

function privateHint(err: unknown): string {
  return err instanceof UnsafeFetchError && /private|this machine/.test(err.message)
    ? " (an LMS on this machine or its network can be registered in development with LTI_ALLOW_PRIVATE_URLS=on, or added by hand on the admin page)"
    : "";
}
const url = z
  .string()
  .refine((s) => URL.canParse(s) && /^https?:$/.test(new URL(s).protocol), "must be an http(s) URL");

/** Dynamic Registration 1.0 section 3.5.1 (platform OpenID configuration) and 3.5.2 (LTI platform configuration). */
export const PlatformConfigurationSchema = z.looseObject({
  issuer: url,
  authorization_endpoint: url,
  registration_endpoint: url,
  jwks_uri: url,
  token_endpoint: url,
  token_endpoint_auth_methods_supported: z.array(z.string()).optional(),
  id_token_signing_alg_values_supported: z.array(z.string()).optional(),
  scopes_supported: z.array(z.string()).optional(),
  authorization_server: z.string().optional(),
  "https://purl.imsglobal.org/spec/lti-platform-configuration": z
    .looseObject({
      product_family_code: z.string().default(""),
      version: z.string().optional(),
      // Moodle sends message type names, the spec objects with a type.
      messages_supported: z.array(z.union([z.string(), z.looseObject({ type: z.string() })])).optional(),
    })
    .optional(),
});
export type PlatformConfiguration = z.infer<typeof PlatformConfigurationSchema>;

/** Section 3.6.2: the registration response; only the client id is required of it. */
export const RegistrationResponseSchema = z.looseObject({
  client_id: z.string().min(1),
  "https://purl.imsglobal.org/spec/lti-tool-configuration": z
    .looseObject({ deployment_id: z.string().optional() })
    .optional(),
});

export class RegistrationError extends Error {
  override name = "RegistrationError";
}

/**
 * Section 3.5.1: "the issuer ... MUST match the domain of the openid_configuration URL". Hosted Canvas is the one
 * known exception in the field: its issuer is canvas.instructure.com while each school's configuration lives on
 * the school's own *.instructure.com host.
 */
export function issuerMatchesConfigUrl(issuer: string, configUrl: string): boolean {
  const i = new URL(issuer).host;
  const c = new URL(configUrl).host;
  if (i === c) return true;
  return /^canvas(\.beta|\.test)?\.instructure\.com$/.test(i) && c.endsWith(".instructure.com");
}

export async function fetchPlatformConfiguration(
  configUrl: string,
  registrationToken: string | undefined,
  policy: FetchPolicy,
): Promise<PlatformConfiguration> {
  if (!URL.canParse(configUrl)) throw new RegistrationError("The LMS sent no valid openid_configuration URL.");
  let res: GuardedResponse;
  try {
    res = await guardedFetch(
      configUrl,
      {
        headers: {
          accept: "application/json",
          ...(registrationToken && { authorization: `Bearer ${registrationToken}` }),
        },
      },
      policy,
    );
  } catch (err) {
    throw new RegistrationError(
      `The LMS's configuration at ${configUrl} could not be fetched (${err instanceof Error ? err.message : String(err)})${privateHint(err)}.`,
    );
  }
  const parsed = PlatformConfigurationSchema.safeParse(safeJson(res.text));
  if (!res.ok || !parsed.success) {
    const issue = parsed.success ? null : parsed.error.issues[0];
    throw new RegistrationError(
      `The LMS's configuration at ${configUrl} is not a valid LTI platform configuration (${res.status}${issue ? `, ${issue.path.join(".")}: ${issue.message}` : ""}).`,
    );
  }
  const config = parsed.data;
  if (!issuerMatchesConfigUrl(config.issuer, configUrl))
    throw new RegistrationError(
      `The LMS says it is ${config.issuer}, but its configuration comes from ${new URL(configUrl).host}; refusing to register it.`,
    );
  const auth = config.token_endpoint_auth_methods_supported;
  if (auth && !auth.includes("private_key_jwt"))
    throw new RegistrationError(
      "The LMS does not accept signed client assertions (private_key_jwt), which LTI 1.3 requires.",
    );
  const algs = config.id_token_signing_alg_values_supported;
  if (algs && !algs.includes("RS256")) throw new RegistrationError("The LMS does not sign launches with RS256.");
  return config;
}

export const productFamilyOf = (c: PlatformConfiguration) =>
  c["https://purl.imsglobal.org/spec/lti-platform-configuration"]?.product_family_code ?? "";

/** The scopes both sides support (a platform that lists none is asked for all but the optional ones). */
export function requestedScopes(c: PlatformConfiguration): string[] {
  const listed = c.scopes_supported;
  return listed ? [...TOOL_SCOPES, ...OPTIONAL_TOOL_SCOPES].filter((s) => listed.includes(s)) : [...TOOL_SCOPES];
}

export async function registerWithPlatform(
  db: Db,
  config: PlatformConfiguration,
  registrationToken: string | undefined,
  urls: ToolUrls,
  policy: FetchPolicy,
): Promise<PlatformView> {
  const request = { ...registrationRequest(urls, productFamilyOf(config)), scope: requestedScopes(config).join(" ") };
  let res: GuardedResponse;
  try {
    res = await guardedFetch(
      config.registration_endpoint,
      {
        method: "POST",
        headers: {
          "content-type": "application/json",
          accept: "application/json",
          ...(registrationToken && { authorization: `Bearer ${registrationToken}` }),
        },
        body: JSON.stringify(request),
      },
      policy,
    );
  } catch (err) {
    throw new RegistrationError(
      `The LMS's registration endpoint could not be reached (${err instanceof Error ? err.message : String(err)})${privateHint(err)}.`,
    );
  }
  const text = res.text;
  if (!res.ok) throw new RegistrationError(`The LMS refused the registration (${res.status}): ${text.slice(0, 300)}`);
  const parsed = RegistrationResponseSchema.safeParse(safeJson(text));
  if (!parsed.success) throw new RegistrationError("The LMS accepted the registration but sent no client_id back.");
  const deploymentId = parsed.data["https://purl.imsglobal.org/spec/lti-tool-configuration"]?.deployment_id;
  const platformName = config["https://purl.imsglobal.org/spec/lti-platform-configuration"];
  return savePlatform(db, {
    issuer: config.issuer,
    clientId: parsed.data.client_id,
    name: platformName?.product_family_code
      ? `${platformName.product_family_code} at ${new URL(config.issuer).host}`
      : new URL(config.issuer).host,
    authUrl: config.authorization_endpoint,
    tokenUrl: config.token_endpoint,
    jwksUrl: config.jwks_uri,
    ...(config.authorization_server &&
      URL.canParse(config.authorization_server) && { tokenAudience: config.authorization_server }),
    deploymentIds: deploymentId ? [deploymentId] : [],
    source: "dynamic",
    productFamily: productFamilyOf(config).slice(0, 60),
  }).catch((err: unknown) => {
    if (err instanceof PlatformError) throw new RegistrationError(`Not registered: ${err.message}.`);
    throw err;
  });
}
