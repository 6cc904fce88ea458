import { describe, expect, it } from "vitest";
import { ConfigError, loadConfig } from "./config.ts";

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
