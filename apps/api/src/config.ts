// Process configuration, read once at start from the environment and validated with zod. A bad value ends the
// process with one line that names the variable and says what to fix.
import { QUIZ_IMAGE_SIZES, type QuizImageSize } from "@volumevisual/quiz-schema";
import { z } from "zod";

const postgresUrl = z
  .string()
  .refine(
    (s) => URL.canParse(s) && /^postgres(ql)?:$/.test(new URL(s).protocol),
    "must be a Postgres URL such as postgresql://user:password@host:5432/database",
  );

const onOff = z.enum(["on", "off"]);

export const ConfigSchema = z.object({
  NODE_ENV: z.enum(["development", "production", "test"]).default("development"),
  PORT: z.coerce
    .number({ error: "must be a whole number" })
    .int("must be a whole number")
    .min(0, "must be 0-65535")
    .max(65535, "must be 0-65535")
    .default(3000),
  /** Unset: 127.0.0.1 while a development switch is on (devSwitchesOn), else 0.0.0.0. */
  HOST: z.string().min(1).optional(),
  DATABASE_URL: postgresUrl.optional(),
  DATA_DIR: z.string().min(1).default(".data"),
  PUBLIC_URL: z
    .string()
    .refine(
      (s) => URL.canParse(s) && /^https?:$/.test(new URL(s).protocol),
      "must be an http(s) URL such as https://volumevisual.example.edu",
    )
    .optional(),
  LOG_LEVEL: z.enum(["fatal", "error", "warn", "info", "debug", "trace", "silent"]).default("info"),
  DEV_SIGNIN: onOff.optional(),
  DB_POOL_SIZE: z.coerce.number().int().min(1).max(200).default(10),
  /** How long start-up waits for the database, and a query for a free or new connection of the pool. */
  DB_CONNECT_TIMEOUT_MS: z.coerce.number().int().min(100).max(120_000).default(5000),
  /** Postgres statement_timeout of every connection: a query running longer is cancelled and answered 503. */
  DB_STATEMENT_TIMEOUT_MS: z.coerce
    .number({ error: "must be a number of milliseconds" })
    .int("must be a whole number")
    .min(100, "must be 100-600000")
    .max(600_000, "must be 100-600000")
    .default(10_000),
  /** The longest an answer save waits for its attempt's row lock before it answers 503 (the player retries). */
  DB_SAVE_LOCK_TIMEOUT_MS: z.coerce
    .number({ error: "must be a number of milliseconds" })
    .int("must be a whole number")
    .min(10, "must be 10-60000")
    .max(60_000, "must be 10-60000")
    .default(2000),
  /** The data set catalogue folder (catalogue/ and volumes/); default the repository's datasets/. */
  DATASETS_ROOT: z.string().min(1).optional(),
  /** Build every data set's meshes and maps in the background at start (default on, off when NODE_ENV=test). */
  DATASETS_PREBUILD: onOff.optional(),
  /** Who may register an LMS by LTI Dynamic Registration: anyone (open), holders of an invite link, or nobody. */
  LTI_REGISTRATION: z.enum(["open", "invite", "off"]).optional(),
  /**
   * Whether dynamic registration may fetch from loopback, link-local and private addresses (an LMS on this machine
   * or the test LMS). Off unless set; refused in production (lti/safe-fetch.ts).
   */
  LTI_ALLOW_PRIVATE_URLS: onOff.default("off"),
  /** 32 random bytes (base64 or hex) that encrypt the tool's private keys at rest (lti/key-encryption.ts). */
  LTI_KEY_ENCRYPTION_KEY: z
    .string()
    .refine(
      (s) => keyBytes(s) !== null,
      "must be 32 random bytes in base64 or hex (make one with `openssl rand -base64 32`)",
    )
    .optional(),
  /** `confirm`: serve on an address other machines reach while a development switch is on (assertServable). */
  DEV_ON_PUBLIC_HOST: z.enum(["refuse", "confirm"]).default("refuse"),
  /** How long grade passback waits before its first retry after the LMS fails; each failure doubles it (max 1 h). */
  LTI_RETRY_MS: z.coerce.number().int().min(1).max(3_600_000).optional(),
  /** Grading worker processes `npm start` runs beside the API (default 1; 0 when NODE_ENV=test). */
  GRADER_WORKERS: z.coerce
    .number({ error: "must be a whole number" })
    .int("must be a whole number")
    .min(0, "must be 0-16")
    .max(16, "must be 0-16")
    .optional(),
  /** Square size in pixels of the renders the grader compares and keeps. */
  GRADER_RENDER_SIZE: z.coerce
    .number({ error: "must be a whole number" })
    .int("must be a whole number")
    .min(64, "must be 64-1024")
    .max(1024, "must be 64-1024")
    .default(256),
  /** How long a worker's claim on a job lasts without renewal: a killed worker's jobs are taken again after it. */
  GRADER_LEASE_SECONDS: z.coerce
    .number({ error: "must be a number of seconds" })
    .min(1, "must be 1-3600")
    .max(3600, "must be 1-3600")
    .default(60),
  /** Most jobs (on one data set) a worker claims at once. */
  GRADER_BATCH: z.coerce
    .number()
    .int("must be a whole number")
    .min(1, "must be 1-500")
    .max(500, "must be 1-500")
    .default(20),
  /** How often an idle worker looks for jobs. */
  GRADER_POLL_MS: z.coerce
    .number()
    .int("must be a whole number")
    .min(50, "must be 50-60000")
    .max(60_000, "must be 50-60000")
    .default(1000),
  /** The longest one render may take before the try fails as `timeout` (and is retried). */
  GRADER_RENDER_TIMEOUT_SECONDS: z.coerce
    .number({ error: "must be a number of seconds" })
    .min(1, "must be 1-600")
    .max(600, "must be 1-600")
    .default(120),
  /** The first wait before a failed grading try is retried; doubles per failure, up to 10 minutes. */
  GRADER_RETRY_MS: z.coerce.number().int("must be a whole number").min(1).max(600_000).default(5000),
  /** How much a course may keep in shared volumes (apps/api/src/course-volumes/), in megabytes of uploaded files. */
  COURSE_VOLUME_QUOTA_MB: z.coerce
    .number({ error: "must be a number of megabytes" })
    .min(1, "must be 1-1048576")
    .max(1_048_576, "must be 1-1048576")
    .default(2048),
  /**
   * The sizes (comma-separated, of 128, 256, 512, 768) of the quiz reference images and figures rendered ahead when
   * a quiz is installed or published (quiz/images/quiz-image-service.ts), or `off`. Default 512, the quiz player's
   * size; off when NODE_ENV=test, whose servers render only what a test asks for.
   */
  QUIZ_IMAGES_AHEAD: z
    .string()
    .regex(/^(off|(128|256|512|768)(,(128|256|512|768))*)$/, "must be off or sizes of 128, 256, 512, 768, e.g. 512")
    .optional(),
  /** The longest one /api/render image may take (anyone may ask for one); past it the request answers 503. */
  RENDER_TIMEOUT_SECONDS: z.coerce
    .number({ error: "must be a number of seconds" })
    .min(1, "must be 1-300")
    .max(300, "must be 1-300")
    .default(20),
});

/** The 32 bytes of a key given in base64 (44 characters) or hex (64), or null when it is neither. */
export function keyBytes(text: string): Buffer | null {
  const t = text.trim();
  if (/^[0-9a-fA-F]{64}$/.test(t)) return Buffer.from(t, "hex");
  if (/^[A-Za-z0-9+/_-]{43}=?$/.test(t)) {
    const b = Buffer.from(t.replace(/-/g, "+").replace(/_/g, "/"), "base64");
    return b.length === 32 ? b : null;
  }
  return null;
}

export type Config = Omit<z.infer<typeof ConfigSchema>, "HOST"> & {
  /** HOST, or its default: loopback while a development switch is on, every address otherwise. */
  HOST: string;
  /** The development sign-in: on unless NODE_ENV=production, where it must be turned on explicitly. */
  devSignIn: boolean;
  /** LTI_REGISTRATION, defaulting to open with the development sign-in and to invite otherwise. */
  ltiRegistration: "open" | "invite" | "off";
  /** GRADER_WORKERS, defaulting to 1 (0 in tests, which start their own workers). */
  graderWorkers: number;
  /** QUIZ_IMAGES_AHEAD as sizes; empty when off. */
  quizImagesAhead: QuizImageSize[];
};

export class ConfigError extends Error {
  override name = "ConfigError";
}

/** Variables whose value is never repeated in an error message (it ends up in terminals and logs). */
const SECRET_VARIABLES = new Set(["LTI_KEY_ENCRYPTION_KEY"]);

/** Parses the environment; throws ConfigError whose message is one line fit to print and exit. */
export function loadConfig(env: NodeJS.ProcessEnv = process.env): Config {
  // Empty strings mean "unset": `PORT= npm start` should not be a parse error.
  const cleaned = Object.fromEntries(Object.entries(env).filter(([, v]) => v !== undefined && v !== ""));
  const parsed = ConfigSchema.safeParse(cleaned);
  if (!parsed.success) {
    const issue = parsed.error.issues[0];
    const key = String(issue?.path[0] ?? "configuration");
    const got = key in cleaned && !SECRET_VARIABLES.has(key) ? ` (got ${JSON.stringify(cleaned[key])})` : "";
    throw new ConfigError(
      `Configuration error: ${key} ${issue?.message ?? "is invalid"}${got}. Fix it in the environment and start again.`,
    );
  }
  const config = parsed.data;
  const production = config.NODE_ENV === "production";
  const devSignIn = config.DEV_SIGNIN ? config.DEV_SIGNIN === "on" : !production;
  // Outside development, registering an LMS takes an invite (or an administrator adding it by hand).
  const ltiRegistration = config.LTI_REGISTRATION ?? (devSignIn && !production ? "open" : "invite");
  const switches = devSwitchesOn({ ...config, devSignIn, ltiRegistration });
  return {
    ...config,
    HOST: config.HOST ?? (switches.length > 0 ? "127.0.0.1" : "0.0.0.0"),
    devSignIn,
    ltiRegistration,
    graderWorkers: config.GRADER_WORKERS ?? (config.NODE_ENV === "test" ? 0 : 1),
    quizImagesAhead: quizImageSizesOf(config.QUIZ_IMAGES_AHEAD ?? (config.NODE_ENV === "test" ? "off" : "512")),
  };
}

function quizImageSizesOf(value: string): QuizImageSize[] {
  if (value === "off") return [];
  return [...new Set(value.split(",").map(Number))].filter((n): n is QuizImageSize =>
    (QUIZ_IMAGE_SIZES as readonly number[]).includes(n),
  );
}

/**
 * The switches that are right for a developer's own machine and wrong for a server others reach: each lets anyone
 * who can reach the port do something only a trusted person should.
 */
export function devSwitchesOn(
  config: Pick<Config, "devSignIn" | "ltiRegistration" | "LTI_ALLOW_PRIVATE_URLS">,
): string[] {
  const on: string[] = [];
  if (config.devSignIn)
    on.push("the development sign-in (anyone can sign in as anyone, tool administrator included; DEV_SIGNIN)");
  if (config.ltiRegistration === "open") on.push("open LMS registration (LTI_REGISTRATION=open)");
  if (config.LTI_ALLOW_PRIVATE_URLS === "on")
    on.push("registration fetches from private addresses (LTI_ALLOW_PRIVATE_URLS=on)");
  return on;
}

/** Loopback only: 127.0.0.0/8, ::1 and localhost. Anything else (0.0.0.0, ::, a LAN address) others may reach. */
export function isLoopbackHost(host: string): boolean {
  const h = host.replace(/^\[|\]$/g, "").toLowerCase();
  return h === "localhost" || h === "::1" || /^127(\.\d{1,3}){3}$/.test(h);
}

/**
 * What a configuration must satisfy to serve (the API only; a grading worker needs none of it). Throws a ConfigError
 * whose message is one line: production needs PUBLIC_URL (URLs given to LMSs would otherwise come from the request's
 * Host header) and takes no development allowances, and a development switch on an address other machines reach
 * needs DEV_ON_PUBLIC_HOST=confirm.
 */
export function assertServable(config: Config): void {
  if (config.NODE_ENV === "production") {
    if (!config.PUBLIC_URL)
      throw new ConfigError(
        "Configuration error: PUBLIC_URL is required in production (the address LMSs and browsers reach this server at, such as https://volumevisual.example.edu).",
      );
    if (config.LTI_REGISTRATION === "open")
      throw new ConfigError(
        "Configuration error: LTI_REGISTRATION=open is for development; in production registration is by invite (LTI_REGISTRATION=invite) or off.",
      );
    if (config.LTI_ALLOW_PRIVATE_URLS === "on")
      throw new ConfigError(
        "Configuration error: LTI_ALLOW_PRIVATE_URLS=on is for development; in production registration only fetches from public https addresses.",
      );
  }
  const switches = devSwitchesOn(config);
  if (switches.length > 0 && !isLoopbackHost(config.HOST) && config.DEV_ON_PUBLIC_HOST !== "confirm")
    throw new ConfigError(
      `Configuration error: HOST ${config.HOST} is reachable from other machines while ${switches.join(" and ")} ${switches.length > 1 ? "are" : "is"} on. Turn ${switches.length > 1 ? "them" : "it"} off (NODE_ENV=production does), listen on HOST=127.0.0.1, or set DEV_ON_PUBLIC_HOST=confirm to serve like this anyway.`,
    );
}

/** For a process's entry point: ends it with one line on stderr. */
export function exitWithMessage(message: string): never {
  process.stderr.write(`${message}\n`);
  process.exit(1);
}

/** For a process's entry point: the configuration, or the end of the process with the line that says what to fix. */
export function loadConfigOrExit(env: NodeJS.ProcessEnv = process.env): Config {
  try {
    return loadConfig(env);
  } catch (err) {
    exitWithMessage(err instanceof ConfigError ? err.message : String(err));
  }
}
