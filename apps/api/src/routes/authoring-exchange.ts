// Reuse of questions for instructors (apps/api/src/authoring/exchange/): the question bank across the courses
// where the user teaches, copying questions into a course quiz's draft, importing a quiz file as a new course quiz,
// and exporting a quiz as the shipped YAML format, a QTI 2.1 package or Moodle XML. Which quizzes may be read is
// authoring/readable.ts's rule; writes reach only quizzes of the session's course.
import {
  CopyQuestionsSchema,
  CourseQuizDraftSchema,
  CreatedQuizSchema,
  ImportIssuesSchema,
  ImportYamlSchema,
  QuestionBankSchema,
} from "@volumevisual/quiz-schema";
import type { Request, Response } from "express";
import { Router } from "express";
import { z } from "zod";
import { questionBank } from "../authoring/exchange/bank.ts";
import { copyQuestions } from "../authoring/exchange/copy-questions.ts";
import { exportSource, validQuiz, type ExportSource } from "../authoring/exchange/export-source.ts";
import { importQuiz } from "../authoring/exchange/import-quiz.ts";
import { moodleXml } from "../authoring/exchange/moodle-xml.ts";
import { qtiPackage, qtiZip } from "../authoring/exchange/qti.ts";
import { quizToYaml } from "../authoring/exchange/quiz-yaml.ts";
import { diskImageStorage, type CourseImageStorage } from "../authoring/images/image-storage.ts";
import type { AppContext } from "../context.ts";
import { defineRoute } from "../http/api-route.ts";
import { fileNamePart } from "../http/csv-download.ts";
import { unprocessable } from "../http/errors.ts";
import { named } from "../http/openapi.ts";
import { courseImageDir } from "./course-images.ts";

const INSTRUCTOR = ["instructor"] as const;
const QuizParams = z.object({ quizId: z.string().min(1).max(64) });
const VersionQuery = z.object({ version: z.coerce.number().int().positive().max(1_000_000).optional() });

for (const [schema, id] of [
  [QuestionBankSchema, "QuestionBank"],
  [CopyQuestionsSchema, "CopyQuestions"],
  [ImportYamlSchema, "ImportYaml"],
  [ImportIssuesSchema, "ImportIssues"],
  [CourseQuizDraftSchema, "CourseQuizDraft"],
  [CreatedQuizSchema, "CreatedQuiz"],
] as const)
  if (!named.get(schema)) named.add(schema, { id });

/** The origin links in exported texts are made absolute on (course images are linked as /api/...). */
function baseUrl(ctx: AppContext, req: Request): string {
  return (ctx.config.PUBLIC_URL ?? `${req.protocol}://${req.get("host") ?? "localhost"}`).replace(/\/+$/, "");
}

function sendDownload(res: Response, type: string, name: string, body: string | Uint8Array): void {
  res.status(200);
  res.setHeader("Content-Type", type);
  res.setHeader("Content-Disposition", `attachment; filename="${name}"`);
  // Answer keys and rubrics: kept by no cache on the way.
  res.setHeader("Cache-Control", "private, no-store");
  res.send(typeof body === "string" ? body : Buffer.from(body));
}

const fileName = (s: ExportSource, ext: string) => `${fileNamePart(s.quizId) || "quiz"}-${s.label}.${ext}`;

export function authoringExchangeRoutes(ctx: AppContext, given?: CourseImageStorage): Router {
  const router = Router();
  const db = () => ctx.db();
  const storage = given ?? diskImageStorage(courseImageDir(ctx));
  const quiz = "/authoring/quizzes/:quizId";
  const versionNote =
    "The draft by default (a shipped quiz: its current version); `version=N` a published version. A quiz of " +
    "another course is readable where you also teach there; otherwise 404.";

  defineRoute(ctx, router, {
    method: "get",
    path: "/authoring/bank",
    tag: "authoring",
    summary: "The question bank: the shipped quizzes and those of every course where you are an instructor",
    description:
      "Course quizzes as their drafts; each question by id, title, kind, points and its prompt's first line.",
    access: INSTRUCTOR,
    responses: { 200: QuestionBankSchema },
    handler: async ({ auth }) => ({ status: 200 as const, body: await questionBank(db(), auth) }),
  });
  defineRoute(ctx, router, {
    method: "post",
    path: `${quiz}/copy-questions`,
    tag: "authoring",
    summary: "Append copies of another quiz's questions to this course quiz's draft",
    description:
      'A copied id the draft already has is renamed: "q1" -> "q1-copy", then "q1-copy-2", ... Images of another ' +
      "course that the texts link are copied into this course (413 over its quota). 404 for a quiz you may not " +
      "read or a question it lacks.",
    access: INSTRUCTOR,
    params: QuizParams,
    body: CopyQuestionsSchema,
    responses: { 200: CourseQuizDraftSchema },
    errors: [400, 404, 409, 413],
    handler: async ({ auth, params, body }) => ({
      status: 200 as const,
      body: await copyQuestions(db(), storage, auth, params.quizId, body),
    }),
  });
  defineRoute(ctx, router, {
    method: "post",
    path: "/authoring/quizzes/import",
    tag: "authoring",
    summary: "Import a quiz file (the shipped YAML format) as a new, unpublished quiz of the course",
    description:
      "The new quiz gets a fresh id (the file's `id` is replaced). 422 `import_invalid` with `details` (ImportIssues): " +
      "every problem with its line in the file.",
    access: INSTRUCTOR,
    body: ImportYamlSchema,
    responses: { 201: CreatedQuizSchema },
    errors: [400, 422],
    handler: async ({ auth, body }) => {
      const outcome = await importQuiz(db(), auth, body);
      if ("issues" in outcome) {
        const n = outcome.issues.length;
        throw unprocessable(
          `${body.fileName} is not a quiz VolumeVisual can read: ${n} problem${n === 1 ? "" : "s"}, each with its line.`,
          "import_invalid",
          ImportIssuesSchema.parse({ issues: outcome.issues }),
        );
      }
      return { status: 201 as const, body: outcome.created };
    },
  });
  defineRoute(ctx, router, {
    method: "get",
    path: `${quiz}/export.yaml`,
    tag: "authoring",
    summary: "Export a quiz as a file in the shipped YAML format (quizzes/*.yaml)",
    description: `${versionNote} A draft that is not valid yet is written as it is.`,
    access: INSTRUCTOR,
    params: QuizParams,
    query: VersionQuery,
    responses: { 200: { binary: "text/yaml" } },
    errors: [400, 404],
    handler: async ({ auth, params, query, res }) => {
      const source = await exportSource(db(), auth, params.quizId, query.version);
      sendDownload(res, "text/yaml; charset=utf-8", fileName(source, "yaml"), quizToYaml(source.content));
      return { status: 200 as const, body: undefined };
    },
  });
  defineRoute(ctx, router, {
    method: "get",
    path: `${quiz}/export.qti.zip`,
    tag: "authoring",
    summary: "Export the choice and text questions as a QTI 2.1 content package (zip)",
    description:
      `${versionNote} Parameter tasks are left out and named in the manifest's description; the header ` +
      "`X-Left-Out` lists their ids. 409 `draft_invalid` for a draft that is not valid yet.",
    access: INSTRUCTOR,
    params: QuizParams,
    query: VersionQuery,
    responses: { 200: { binary: "application/zip" } },
    errors: [400, 404, 409],
    handler: async ({ auth, params, query, req, res }) => {
      const source = await exportSource(db(), auth, params.quizId, query.version);
      const pkg = qtiPackage(validQuiz(source), baseUrl(ctx, req));
      res.setHeader("X-Left-Out", pkg.leftOut.map((s) => s.split(" ")[0]).join(","));
      sendDownload(res, "application/zip", fileName(source, "qti.zip"), qtiZip(pkg));
      return { status: 200 as const, body: undefined };
    },
  });
  defineRoute(ctx, router, {
    method: "get",
    path: `${quiz}/export.moodle.xml`,
    tag: "authoring",
    summary: "Export the choice and text questions as Moodle XML",
    description:
      `${versionNote} Parameter tasks are left out (named in a comment); the header \`X-Left-Out\` lists their ids. ` +
      "409 `draft_invalid` for a draft that is not valid yet.",
    access: INSTRUCTOR,
    params: QuizParams,
    query: VersionQuery,
    responses: { 200: { binary: "application/xml" } },
    errors: [400, 404, 409],
    handler: async ({ auth, params, query, req, res }) => {
      const source = await exportSource(db(), auth, params.quizId, query.version);
      const out = moodleXml(validQuiz(source), baseUrl(ctx, req));
      res.setHeader("X-Left-Out", out.leftOut.map((s) => s.split(" ")[0]).join(","));
      sendDownload(res, "application/xml; charset=utf-8", fileName(source, "moodle.xml"), out.xml);
      return { status: 200 as const, body: undefined };
    },
  });
  return router;
}
