// `npm run load -w @volumevisual/api`: 500 simulated students save answers at 300 requests/s against a real API
// process on a real Postgres (a throwaway database on the machine's server, unless DATABASE_URL is set), and the
// script prints p50/p90/p99 latency, requests/s and errors, beside GET /healthz measured the same way in the same
// run (the peer: the same server, no database). The rate phases are open loop (open-loop.ts: evenly spaced,
// latency from the scheduled time); the saturation phase is autocannon, closed loop. Then it checks that every
// acknowledged save is stored.
// Knobs: LOAD_STUDENTS (500), LOAD_RATE (300), LOAD_SECONDS (30), DB_POOL_SIZE (10).
// Run it alone: `flock /tmp/vv-heavy.lock npm run load -w @volumevisual/api`.
import autocannon, { type Result } from "autocannon";
import { openLoop, percentile, type OpenLoopRequest, type OpenLoopResult } from "./open-loop.ts";
import type { AttemptView, StudentParameterTask } from "@volumevisual/quiz-schema";
import { startChildServer } from "../src/testing/child-server.ts";
import { benchDatabase } from "./bench-database.ts";

const STUDENTS = Number(process.env["LOAD_STUDENTS"] ?? 500);
const RATE = Number(process.env["LOAD_RATE"] ?? 300);
const SECONDS = Number(process.env["LOAD_SECONDS"] ?? 30);
const POOL = process.env["DB_POOL_SIZE"] ?? "10";

interface Student {
  cookie: string;
  attemptId: string;
  params: StudentParameterTask["scene"]["initial"];
  versions: Record<string, number>;
  acked: Record<string, number>;
}

const log = (s: string) => process.stdout.write(`[load] ${s}\n`);

const database = await benchDatabase("vv_load");
const url = database.url;
if (database.throwaway) log(`throwaway database on the machine's Postgres`);
const server = await startChildServer({ DATABASE_URL: url, DB_POOL_SIZE: POOL });
log(`API at ${server.url} (its own process, pool ${POOL})`);

try {
  const students: Student[] = [];
  const started = Date.now();
  for (let i = 0; i < STUDENTS; i += 25) {
    const batch = await Promise.all(
      Array.from({ length: Math.min(25, STUDENTS - i) }, async (_, k) => {
        const res = await fetch(`${server.url}/api/dev/sign-in`, {
          method: "POST",
          headers: { "content-type": "application/json" },
          body: JSON.stringify({ name: `Load student ${i + k}`, role: "student" }),
        });
        const cookie = (res.headers.get("set-cookie") ?? "").split(";")[0] ?? "";
        const headers = { cookie };
        const list = (await (await fetch(`${server.url}/api/placements`, { headers })).json()) as {
          placements: { id: string }[];
        };
        const view = (await (
          await fetch(`${server.url}/api/placements/${list.placements[0]?.id}/attempts`, { method: "POST", headers })
        ).json()) as AttemptView;
        const q6 = view.quiz.questions.find((q) => q.id === "q6") as StudentParameterTask;
        return { cookie, attemptId: view.attempt.id, params: q6.scene.initial, versions: {}, acked: {} };
      }),
    );
    students.push(...batch);
  }
  log(`${STUDENTS} students signed in with an attempt each (${((Date.now() - started) / 1000).toFixed(1)} s)`);

  // Half the saves are parameter tasks (the player saves while sliders move), the rest text and choices.
  const QUESTIONS = ["q6", "q1", "q6", "q3"];
  let next = 0;
  const nextSave = (): {
    path: string;
    headers: Record<string, string>;
    body: string;
    ack: (status: number) => void;
  } => {
    const n = next++;
    const s = students[n % students.length]!;
    const q = QUESTIONS[Math.floor(n / students.length) % QUESTIONS.length]!;
    const version = (s.versions[q] = (s.versions[q] ?? 0) + 1);
    const value =
      q === "q6"
        ? {
            kind: "parameter-task",
            params: {
              ...s.params,
              transferFunction: {
                ...s.params.transferFunction,
                opacityNodes: [
                  ...s.params.transferFunction.opacityNodes,
                  { value: 0.2, opacity: (version % 50) / 100 },
                ],
              },
            },
          }
        : q === "q1"
          ? { kind: "text", text: `Draft ${version}: DVR shows the whole field; IR shows one surface. `.repeat(3) }
          : {
              kind: "multiple-choice",
              optionIds: version % 2 ? ["sampling", "lighting"] : ["sampling", "image-size", "lighting"],
            };
    return {
      path: `/api/attempts/${s.attemptId}/answers/${q}`,
      headers: { cookie: s.cookie, "content-type": "application/json" },
      body: JSON.stringify({ version, value }),
      ack: (status) => {
        if (status === 200) s.acked[q] = Math.max(s.acked[q] ?? 0, version);
      },
    };
  };

  interface Row {
    p50: number;
    p90: number;
    p99: number;
    max: number;
    rps: number;
    errors: number;
  }
  const fromOpenLoop = (r: OpenLoopResult): Row => {
    const sorted = [...r.latenciesMs].sort((a, b) => a - b);
    return {
      p50: percentile(sorted, 50),
      p90: percentile(sorted, 90),
      p99: percentile(sorted, 99),
      max: sorted.at(-1) ?? NaN,
      rps: r.latenciesMs.length / r.seconds,
      errors: r.errors + r.non2xx,
    };
  };
  const fromAutocannon = (r: Result): Row => ({
    p50: r.latency.p50,
    p90: r.latency.p90,
    p99: r.latency.p99,
    max: r.latency.max,
    rps: r.requests.average,
    errors: r.errors + r.timeouts + r.non2xx,
  });
  const saves = (i: number): OpenLoopRequest => {
    void i;
    const r = nextSave();
    return { method: "PUT", path: r.path, headers: r.headers, body: r.body, onResponse: r.ack };
  };

  log(`warming up: 5 s of saves at ${RATE}/s`);
  await openLoop(server.url, RATE, 5, saves, STUDENTS);
  log(`peer: GET /healthz at ${RATE}/s for 10 s (open loop, evenly spaced)`);
  const peer = fromOpenLoop(
    await openLoop(server.url, RATE, 10, () => ({ method: "GET", path: "/healthz" }), STUDENTS),
  );
  log(
    `saves: PUT /api/attempts/:id/answers/:question at ${RATE}/s for ${SECONDS} s (open loop, up to ${STUDENTS} sockets)`,
  );
  const target = fromOpenLoop(await openLoop(server.url, RATE, SECONDS, saves, STUDENTS));
  log("saturation: autocannon, 50 connections as fast as they go, 10 s");
  const flat = fromAutocannon(
    await autocannon({
      url: server.url,
      connections: 50,
      duration: 10,
      timeout: 10,
      requests: [
        {
          method: "PUT",
          setupRequest: (req, context) => {
            const r = nextSave();
            context["ack"] = r.ack;
            return { ...req, path: r.path, headers: r.headers, body: r.body };
          },
          onResponse: (status, _body, context) => (context["ack"] as (s: number) => void)(status),
        },
      ],
    }),
  );

  const fmt = (x: number, d = 1) => x.toFixed(d).padStart(8);
  const row = (name: string, r: Row) =>
    `${name.padEnd(38)}${fmt(r.p50)}${fmt(r.p90)}${fmt(r.p99)}${fmt(r.max, 0)}${fmt(r.rps, 0)}${String(r.errors).padStart(8)}`;
  process.stdout.write(
    `\n${"".padEnd(38)}${["p50 ms", "p90 ms", "p99 ms", "max ms", "req/s", "errors"].map((h) => h.padStart(8)).join("")}\n`,
  );
  process.stdout.write(`${row(`GET /healthz @${RATE}/s (peer)`, peer)}\n`);
  process.stdout.write(`${row(`save answer @${RATE}/s, ${STUDENTS} students`, target)}\n`);
  process.stdout.write(`${row("save answer, saturated (50 conn.)", flat)}\n`);
  const met = target.p99 <= 50 && target.rps >= RATE * 0.95 && target.errors === 0;
  process.stdout.write(
    `\nsave p99 / healthz p99: ${(target.p99 / Math.max(peer.p99, 0.001)).toFixed(1)}x; target p99 <= 50 ms at ${RATE}/s: ${met ? "met" : "NOT met"}\n`,
  );

  // Every acknowledged save is in the database, at its version or a later one.
  let checked = 0;
  let lost = 0;
  for (const s of students) {
    const view = (await (
      await fetch(`${server.url}/api/attempts/${s.attemptId}`, { headers: { cookie: s.cookie } })
    ).json()) as AttemptView;
    for (const [q, version] of Object.entries(s.acked)) {
      checked++;
      const stored = view.answers.find((a) => a.questionId === q);
      if (!stored || stored.version < version) lost++;
    }
  }
  process.stdout.write(`acknowledged saves checked: ${checked}, lost: ${lost}\n`);
  if (lost > 0) process.exitCode = 1;
} finally {
  server.process.kill("SIGTERM");
  await server.exited;
  await database.drop();
}
