// `npm start` grades with no extra command: the API on its embedded database (no DATABASE_URL) runs a grading
// worker process of its own (GRADER_WORKERS, 1 unless tests say otherwise), which reaches the embedded database over
// its loopback port. A student's parameter answers submitted through the API come back graded by it.
import { mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import type { AttemptView, ParameterTask, StaffAttemptView } from "@volumevisual/quiz-schema";
import { readFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { afterAll, describe, expect, it } from "vitest";
import { parseQuizYaml } from "../quiz/load-yaml.ts";
import { startChildServer, type ChildServer } from "../testing/child-server.ts";
import { waitFor } from "../testing/grading.ts";

const root = fileURLToPath(new URL("../../../../", import.meta.url));
const quiz = parseQuizYaml(readFileSync(join(root, "quizzes/volumevisual-paper.yaml"), "utf8"), "paper.yaml");
const task = (id: string) => quiz.questions.find((q) => q.id === id) as ParameterTask;

const dataDir = mkdtempSync(join(tmpdir(), "vv-embedded-grading-"));
let server: ChildServer | null = null;
afterAll(async () => {
  server?.process.kill("SIGTERM");
  await server?.exited;
  rmSync(dataDir, { recursive: true, force: true });
});

async function signIn(name: string, role: string): Promise<Record<string, string>> {
  const res = await fetch(`${server!.url}/api/dev/sign-in`, {
    method: "POST",
    headers: { "content-type": "application/json" },
    body: JSON.stringify({ name, role }),
  });
  expect(res.status).toBe(201);
  return { cookie: (res.headers.get("set-cookie") ?? "").split(";")[0]!, "content-type": "application/json" };
}

describe("npm start on the embedded database", () => {
  it("grades a submitted answer with its own worker", async () => {
    server = await startChildServer({ DATA_DIR: dataDir, GRADER_WORKERS: "1", GRADER_RENDER_SIZE: "128" }, 120_000);
    const student = await signIn("Emma Embedded", "student");
    const { placements } = (await (await fetch(`${server.url}/api/placements`, { headers: student })).json()) as {
      placements: { id: string }[];
    };
    const view = (await (
      await fetch(`${server.url}/api/placements/${placements[0]!.id}/attempts`, { method: "POST", headers: student })
    ).json()) as AttemptView;
    for (const id of ["q10", "q14"]) {
      const saved = await fetch(`${server.url}/api/attempts/${view.attempt.id}/answers/${id}`, {
        method: "PUT",
        headers: student,
        body: JSON.stringify({ version: 1, value: { kind: "parameter-task", params: task(id).reference } }),
      });
      expect(saved.status).toBe(200);
    }
    expect(
      (await fetch(`${server.url}/api/attempts/${view.attempt.id}/submit`, { method: "POST", headers: student }))
        .status,
    ).toBe(200);
    const ta = await signIn("Ted TA", "ta");
    const review = await waitFor(
      "the grader's scores",
      async () => {
        const r = (await (
          await fetch(`${server!.url}/api/attempts/${view.attempt.id}/review`, { headers: ta })
        ).json()) as StaffAttemptView;
        const graded = r.scores.filter((s) => ["q10", "q14"].includes(s.questionId) && s.source === "grader");
        return graded.length === 2 ? r : null;
      },
      90_000,
    );
    for (const id of ["q10", "q14"]) {
      const s = review.scores.find((x) => x.questionId === id)!;
      expect(s.points, id).toBeGreaterThanOrEqual(90);
      expect(s.images?.student, id).toMatch(/\.png\?v=/);
    }
    expect(server.stderr()).not.toMatch(/bind message|prepared statement/);
  });
});
