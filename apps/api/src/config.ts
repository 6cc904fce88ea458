// Process configuration, read once at start from the environment and validated with zod. A bad value ends the
// process with one line that names the variable and says what to fix (issue 2, item 2).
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
  HOST: z.string().min(1).default("0.0.0.0"),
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
  DB_CONNECT_TIMEOUT_MS: z.coerce.number().int().min(100).max(120_000).default(5000),
  /** The data set catalogue folder (catalogue/ and volumes/); default the repository's datasets/. */
  DATASETS_ROOT: z.string().min(1).optional(),
  /** Build every data set's meshes and maps in the background at start (default on, off when NODE_ENV=test). */
  DATASETS_PREBUILD: onOff.optional(),
  /** Who may register an LMS by LTI Dynamic Registration: anyone (open), holders of an invite link, or nobody. */
  LTI_REGISTRATION: z.enum(["open", "invite", "off"]).optional(),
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
});

export type Config = z.infer<typeof ConfigSchema> & {
  /** The development sign-in: on unless NODE_ENV=production, where it must be turned on explicitly. */
  devSignIn: boolean;
  /** LTI_REGISTRATION, defaulting to open with the development sign-in and to invite otherwise. */
  ltiRegistration: "open" | "invite" | "off";
  /** GRADER_WORKERS, defaulting to 1 (0 in tests, which start their own workers). */
  graderWorkers: number;
};

export class ConfigError extends Error {
  override name = "ConfigError";
}

/** Parses the environment; throws ConfigError whose message is one line fit to print and exit. */
export function loadConfig(env: NodeJS.ProcessEnv = process.env): Config {
  // Empty strings mean "unset": `PORT= npm start` should not be a parse error.
  const cleaned = Object.fromEntries(Object.entries(env).filter(([, v]) => v !== undefined && v !== ""));
  const parsed = ConfigSchema.safeParse(cleaned);
  if (!parsed.success) {
    const issue = parsed.error.issues[0];
    const key = String(issue?.path[0] ?? "configuration");
    const got = key in cleaned ? ` (got ${JSON.stringify(cleaned[key])})` : "";
    throw new ConfigError(
      `Configuration error: ${key} ${issue?.message ?? "is invalid"}${got}. Fix it in the environment and start again.`,
    );
  }
  const config = parsed.data;
  const devSignIn = config.DEV_SIGNIN ? config.DEV_SIGNIN === "on" : config.NODE_ENV !== "production";
  return {
    ...config,
    devSignIn,
    ltiRegistration: config.LTI_REGISTRATION ?? (devSignIn ? "open" : "invite"),
    graderWorkers: config.GRADER_WORKERS ?? (config.NODE_ENV === "test" ? 0 : 1),
  };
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
