import { describe, expect, it } from "vitest";
import { assertServable, ConfigError, devSwitchesOn, loadConfig } from "./config.ts";

describe("loadConfig", () => {
  it("has defaults for a newcomer's `npm start`", () => {
    const config = loadConfig({});
    expect(config.PORT).toBe(3000);
    expect(config.DATA_DIR).toBe(".data");
    expect(config.DATABASE_URL).toBeUndefined();
    expect(config.devSignIn).toBe(true);
  });

  it("turns the development sign-in off in production unless configured", () => {
    expect(loadConfig({ NODE_ENV: "production" }).devSignIn).toBe(false);
    expect(loadConfig({ NODE_ENV: "production", DEV_SIGNIN: "on" }).devSignIn).toBe(true);
    expect(loadConfig({ DEV_SIGNIN: "off" }).devSignIn).toBe(false);
  });

  it("runs one grading worker beside the API, none in tests unless asked, and N when told", () => {
    expect(loadConfig({}).graderWorkers).toBe(1);
    expect(loadConfig({ NODE_ENV: "test" }).graderWorkers).toBe(0);
    expect(loadConfig({ GRADER_WORKERS: "0" }).graderWorkers).toBe(0);
    expect(loadConfig({ GRADER_WORKERS: "3" }).graderWorkers).toBe(3);
    expect(loadConfig({ NODE_ENV: "test", GRADER_WORKERS: "2" }).graderWorkers).toBe(2);
  });

  it("renders quiz images ahead at the player's size, not in tests unless asked, at the sizes it is told", () => {
    expect(loadConfig({}).quizImagesAhead).toEqual([512]);
    expect(loadConfig({ NODE_ENV: "test" }).quizImagesAhead).toEqual([]);
    expect(loadConfig({ NODE_ENV: "test", QUIZ_IMAGES_AHEAD: "128" }).quizImagesAhead).toEqual([128]);
    expect(loadConfig({ QUIZ_IMAGES_AHEAD: "512,768,512" }).quizImagesAhead).toEqual([512, 768]);
    expect(loadConfig({ QUIZ_IMAGES_AHEAD: "off" }).quizImagesAhead).toEqual([]);
    expect(() => loadConfig({ QUIZ_IMAGES_AHEAD: "500" })).toThrow(
      'Configuration error: QUIZ_IMAGES_AHEAD must be off or sizes of 128, 256, 512, 768, e.g. 512 (got "500").',
    );
  });

  it("treats empty variables as unset", () => {
    expect(loadConfig({ PORT: "", DATABASE_URL: "" }).PORT).toBe(3000);
  });

  it.each([
    [{ PORT: "70000" }, /^Configuration error: PORT must be 0-65535 \(got "70000"\)/],
    [{ PORT: "3.5" }, /PORT must be a whole number/],
    [{ DATABASE_URL: "postgres//x" }, /DATABASE_URL must be a Postgres URL/],
    [{ PUBLIC_URL: "ftp://example.edu" }, /PUBLIC_URL must be an http\(s\) URL/],
    [{ LOG_LEVEL: "loud" }, /LOG_LEVEL/],
    [{ GRADER_WORKERS: "two" }, /^Configuration error: GRADER_WORKERS must be a whole number \(got "two"\)/],
    [{ GRADER_WORKERS: "-1" }, /GRADER_WORKERS must be 0-16/],
    [{ GRADER_WORKERS: "17" }, /GRADER_WORKERS must be 0-16/],
    [{ GRADER_RENDER_SIZE: "32" }, /GRADER_RENDER_SIZE must be 64-1024/],
    [{ GRADER_LEASE_SECONDS: "0" }, /GRADER_LEASE_SECONDS must be 1-3600/],
  ])("explains %o in one line", (env, message) => {
    let error: unknown;
    try {
      loadConfig(env);
    } catch (err) {
      error = err;
    }
    expect(error).toBeInstanceOf(ConfigError);
    expect((error as Error).message).toMatch(message);
    expect((error as Error).message).not.toContain("\n");
  });
});

describe("secure defaults", () => {
  const production = { NODE_ENV: "production", PUBLIC_URL: "https://vv.example.edu" };
  const problem = (env: Record<string, string>) => {
    try {
      assertServable(loadConfig(env));
      return null;
    } catch (err) {
      expect(err).toBeInstanceOf(ConfigError);
      expect((err as Error).message).not.toContain("\n");
      return (err as Error).message;
    }
  };

  it("listens on loopback only while a development switch is on, unless HOST says otherwise", () => {
    expect(loadConfig({}).HOST).toBe("127.0.0.1");
    expect(loadConfig({ NODE_ENV: "test" }).HOST).toBe("127.0.0.1");
    expect(loadConfig({ DEV_SIGNIN: "off" }).HOST).toBe("0.0.0.0");
    expect(loadConfig({ DEV_SIGNIN: "off", LTI_REGISTRATION: "open" }).HOST).toBe("127.0.0.1");
    expect(loadConfig(production).HOST).toBe("0.0.0.0");
    expect(loadConfig({ HOST: "0.0.0.0" }).HOST).toBe("0.0.0.0");
  });

  it("names the switches that are on: the development sign-in, open registration, private registration URLs", () => {
    expect(devSwitchesOn(loadConfig({}))).toEqual([
      expect.stringMatching(/development sign-in .*tool administrator/),
      expect.stringMatching(/LTI_REGISTRATION=open/),
    ]);
    expect(devSwitchesOn(loadConfig({ LTI_ALLOW_PRIVATE_URLS: "on", DEV_SIGNIN: "off" }))).toEqual([
      expect.stringMatching(/LTI_ALLOW_PRIVATE_URLS=on/),
    ]);
    expect(devSwitchesOn(loadConfig(production))).toEqual([]);
  });

  it("serves a development switch on an address others reach only when confirmed", () => {
    expect(problem({})).toBeNull();
    expect(problem({ HOST: "::1" })).toBeNull();
    expect(problem({ HOST: "0.0.0.0" })).toMatch(
      /^Configuration error: HOST 0\.0\.0\.0 is reachable from other machines while the development sign-in .* are on\..*DEV_ON_PUBLIC_HOST=confirm/,
    );
    expect(problem({ HOST: "192.168.1.20", DEV_SIGNIN: "off", LTI_REGISTRATION: "open" })).toMatch(
      /LTI_REGISTRATION=open/,
    );
    expect(problem({ HOST: "0.0.0.0", DEV_ON_PUBLIC_HOST: "confirm" })).toBeNull();
    expect(problem({ ...production, DEV_SIGNIN: "on", HOST: "0.0.0.0" })).toMatch(/development sign-in/);
    expect(problem({ ...production, HOST: "0.0.0.0" })).toBeNull();
  });

  it("needs PUBLIC_URL in production, where registration is by invite and fetches public https addresses only", () => {
    expect(problem({ NODE_ENV: "production" })).toMatch(/^Configuration error: PUBLIC_URL is required in production/);
    expect(loadConfig({ ...production, DEV_SIGNIN: "on" }).ltiRegistration).toBe("invite");
    expect(problem({ ...production, LTI_REGISTRATION: "open" })).toMatch(/LTI_REGISTRATION=open is for development/);
    expect(problem({ ...production, LTI_ALLOW_PRIVATE_URLS: "on" })).toMatch(
      /LTI_ALLOW_PRIVATE_URLS=on is for development/,
    );
  });

  it("takes a key for the tool's private keys only as 32 bytes of base64 or hex", () => {
    const b64 = Buffer.alloc(32, 7).toString("base64");
    expect(loadConfig({ LTI_KEY_ENCRYPTION_KEY: b64 }).LTI_KEY_ENCRYPTION_KEY).toBe(b64);
    expect(loadConfig({ LTI_KEY_ENCRYPTION_KEY: "ab".repeat(32) }).LTI_KEY_ENCRYPTION_KEY).toBe("ab".repeat(32));
    for (const bad of ["secret", Buffer.alloc(16).toString("base64"), "zz".repeat(32)])
      expect(() => loadConfig({ LTI_KEY_ENCRYPTION_KEY: bad })).toThrow(
        /^Configuration error: LTI_KEY_ENCRYPTION_KEY must be 32 random bytes in base64 or hex/,
      );
  });
});
