// `npm run lti -- <command>`: platforms and deployments, the tool's keys, and one-time links for the admin page
// and for dynamic registration. Works on DATABASE_URL, or on the embedded database in DATA_DIR when the server is
// not running (the two cannot share it).
import { resolve } from "node:path";
import { parseArgs } from "node:util";
import { ConfigError, keyBytes, loadConfig, type Config } from "../config.ts";
import type { Db } from "../db/client.ts";
import { withCommandDatabase } from "../db/command-database.ts";
import { createAdminToken } from "./admin-auth.ts";
import { ensureToolKey, listToolKeys, rotateToolKey, useKeyEncryption } from "./keys.ts";
import {
  addDeployment,
  listPlatforms,
  PlatformError,
  platformsFor,
  removeDeployment,
  removePlatform,
  savePlatform,
  type PlatformView,
} from "./platforms.ts";

const USAGE = `usage: npm run lti -- <command>

  platform add --issuer URL --client-id ID --auth-url URL --token-url URL --jwks-url URL
               [--deployment-id ID ...] [--name NAME] [--token-audience URL]
                              register an LMS (or update the one with this issuer and client id)
  platform list               every registered LMS and its deployments
  platform remove --issuer URL --client-id ID
  deployment add --issuer URL --client-id ID --deployment-id ID
  deployment remove --issuer URL --client-id ID --deployment-id ID
  keys list                   the tool's published signing keys
  keys rotate                 a new signing key (the old one stays published for 7 days)
  admin-link                  a one-time sign-in link for the admin page (15 minutes)
  register-url                a one-time dynamic registration URL for an LMS administrator (7 days)

The server's address comes from PUBLIC_URL (or http://localhost:PORT).`;

class UsageError extends Error {}

function option(values: Record<string, string | string[] | boolean | undefined>, name: string): string {
  const v = values[name];
  if (typeof v !== "string" || v.trim() === "") throw new UsageError(`--${name} is required`);
  return v.trim();
}

async function onePlatform(db: Db, values: Record<string, string | string[] | boolean | undefined>) {
  const found = await platformsFor(db, option(values, "issuer"), option(values, "client-id"));
  if (!found[0]) throw new UsageError("no platform with that issuer and client id (see: npm run lti -- platform list)");
  return found[0];
}

function printPlatform(p: PlatformView): void {
  console.log(`${p.issuer}  client id ${p.clientId}${p.name ? `  (${p.name})` : ""}  [${p.source}]`);
  console.log(`  auth   ${p.authUrl}\n  token  ${p.tokenUrl}\n  jwks   ${p.jwksUrl}`);
  console.log(`  deployments: ${p.deployments.map((d) => d.deploymentId).join(", ") || "none (launches are refused)"}`);
}

export async function runCli(argv: string[], db: Db, config: Config): Promise<number> {
  const [group = "help", action = ""] = argv;
  const { values } = parseArgs({
    args: argv.slice(group === "admin-link" || group === "register-url" ? 1 : 2),
    options: {
      issuer: { type: "string" },
      "client-id": { type: "string" },
      "auth-url": { type: "string" },
      "token-url": { type: "string" },
      "jwks-url": { type: "string" },
      "deployment-id": { type: "string", multiple: true },
      name: { type: "string" },
      "token-audience": { type: "string" },
    },
    strict: true,
  });
  const base = (config.PUBLIC_URL ?? `http://localhost:${config.PORT}`).replace(/\/+$/, "");
  const key = `${group} ${action}`.trim();
  switch (key) {
    case "platform add": {
      const audience = values["token-audience"];
      const p = await savePlatform(db, {
        issuer: option(values, "issuer"),
        clientId: option(values, "client-id"),
        authUrl: option(values, "auth-url"),
        tokenUrl: option(values, "token-url"),
        jwksUrl: option(values, "jwks-url"),
        name: values.name ?? "",
        ...(audience !== undefined && { tokenAudience: audience }),
        deploymentIds: values["deployment-id"] ?? [],
        source: "cli",
      });
      console.log("saved:");
      printPlatform(p);
      return 0;
    }
    case "platform list": {
      const all = await listPlatforms(db);
      if (all.length === 0) console.log("no platforms registered");
      for (const p of all) printPlatform(p);
      return 0;
    }
    case "platform remove": {
      const p = await onePlatform(db, values);
      await removePlatform(db, p.id);
      console.log(`removed ${p.issuer} (client id ${p.clientId}); its courses, students and grades stay`);
      return 0;
    }
    case "deployment add":
    case "deployment remove": {
      const p = await onePlatform(db, values);
      const ids = values["deployment-id"] ?? [];
      if (ids.length === 0) throw new UsageError("--deployment-id is required");
      for (const id of ids) {
        if (action === "add") await addDeployment(db, p.id, id);
        else if (!(await removeDeployment(db, p.id, id))) throw new UsageError(`no deployment ${id} on that platform`);
      }
      console.log(`${action === "add" ? "added" : "removed"} ${ids.join(", ")}`);
      return 0;
    }
    case "keys list":
      await ensureToolKey(db);
      for (const k of await listToolKeys(db))
        console.log(
          `${k.kid}  made ${k.createdAt.toISOString()}  ${k.retiredAt ? `retired ${k.retiredAt.toISOString()}` : "signing"}`,
        );
      return 0;
    case "keys rotate": {
      const k = await rotateToolKey(db);
      console.log(`new signing key ${k.kid}; the previous one stays published for 7 days`);
      return 0;
    }
    case "admin-link": {
      const { token } = await createAdminToken(db, "link");
      console.log(`${base}/lti/admin/sign-in?token=${token}\n(good once, for 15 minutes)`);
      return 0;
    }
    case "register-url": {
      const { token } = await createAdminToken(db, "registration");
      console.log(
        `${base}/lti/register?invite=${token}\n(paste it into the LMS as the tool's registration URL; good once, for 7 days)`,
      );
      return 0;
    }
    case "help":
      console.log(USAGE);
      return 0;
    default:
      throw new UsageError(`unknown command "${key}"`);
  }
}

async function main(): Promise<number> {
  let config: Config;
  try {
    config = loadConfig();
  } catch (err) {
    console.error(err instanceof ConfigError ? err.message : String(err));
    return 1;
  }
  try {
    return await withCommandDatabase(config, 2, (db) => {
      // Keys this command writes (`keys rotate`) are sealed as the server seals them (lti/key-encryption.ts).
      useKeyEncryption(db, config.LTI_KEY_ENCRYPTION_KEY ? keyBytes(config.LTI_KEY_ENCRYPTION_KEY) : null);
      return runCli(process.argv.slice(2), db, config);
    });
  } catch (err) {
    if (err instanceof UsageError || err instanceof PlatformError || err instanceof ConfigError) {
      console.error(`${err.message}\n\n${USAGE}`);
      return 2;
    }
    if (err instanceof TypeError && (err as { code?: string }).code?.startsWith("ERR_PARSE_ARGS")) {
      console.error(`${err.message}\n\n${USAGE}`);
      return 2;
    }
    console.error(err instanceof Error ? err.message : String(err));
    return 1;
  }
}

if (process.argv[1] && import.meta.url === new URL(`file://${resolve(process.argv[1])}`).href)
  process.exitCode = await main();
