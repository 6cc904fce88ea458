// A placement's survey: staff attach, change and remove it; students read it and respond. Named responses are
// upserted and editable until the survey closes; an anonymous response is stored without any link to its student
// (docs/survey.md "Anonymity"), so it is sent once and never read back. SurveyCompletion records who responded,
// for both kinds, for the required "before" survey (startAttempt) and the response counts.
import { randomInt } from "node:crypto";
import type {
  PlacementSurvey,
  PlacementSurveyInput,
  Survey,
  SurveyAnswers,
  SurveyCatalogue,
  SurveyView,
} from "@volumevisual/quiz-schema";
import { SurveySchema } from "@volumevisual/quiz-schema";
import type { Auth } from "../auth/session.ts";
import type { Db } from "../db/client.ts";
import { badRequest, conflict, notFound } from "../http/errors.ts";
import type { Logger } from "../logger.ts";
import { checkAnswers } from "./answers.ts";
import { installedSurveys } from "./load-surveys.ts";

type Tx = Parameters<Parameters<Db["$transaction"]>[0]>[0];

export function surveyCatalogue(log?: Logger): SurveyCatalogue {
  return {
    surveys: installedSurveys(log).map(({ survey }) => ({
      id: survey.id,
      title: survey.title,
      description: survey.description,
      items: survey.items.length,
    })),
  };
}

const responseCount = (db: Db | Tx, placementId: string) =>
  db.surveyCompletion.count({ where: { resourceLinkId: placementId } });

/** Locks the placement's survey row until the transaction ends: responses and settings changes take turns. */
async function lockSurvey(tx: Tx, placementId: string): Promise<void> {
  await tx.$queryRaw`SELECT 1 FROM "PlacementSurvey" WHERE "resourceLinkId" = ${placementId}::uuid FOR UPDATE`;
}

export async function surveySettings(db: Db, placementId: string): Promise<PlacementSurvey | null> {
  const row = await db.placementSurvey.findUnique({ where: { resourceLinkId: placementId } });
  if (!row) return null;
  return {
    surveyId: row.surveyId,
    title: SurveySchema.parse(row.content).title,
    position: row.position,
    required: row.required,
    anonymous: row.anonymous,
    closesAt: row.closesAt?.toISOString() ?? null,
    responses: await responseCount(db, placementId),
  };
}

/**
 * Attaches a survey (a snapshot of the installed file) or changes how it is attached. Once someone responded,
 * neither the survey nor `anonymous` may change (409): their answers were given to that survey under that promise.
 */
export async function putSurveySettings(
  db: Db,
  placementId: string,
  input: PlacementSurveyInput,
): Promise<PlacementSurvey> {
  const installed = installedSurveys().find((s) => s.survey.id === input.surveyId);
  if (!installed) {
    const ids = installedSurveys().map((s) => `"${s.survey.id}"`);
    throw badRequest(
      `There is no installed survey "${input.surveyId}"; pick one of ${ids.join(", ") || "none (surveys/ is empty)"}.`,
      "unknown_survey",
    );
  }
  await db.$transaction(async (tx) => {
    await lockSurvey(tx, placementId);
    const existing = await tx.placementSurvey.findUnique({ where: { resourceLinkId: placementId } });
    const responses = existing ? await responseCount(tx, placementId) : 0;
    if (existing && responses > 0) {
      if (existing.surveyId !== input.surveyId)
        throw conflict(
          `${responses} student${responses === 1 ? " has" : "s have"} answered "${existing.surveyId}"; remove it ` +
            "with its responses before attaching another survey.",
          "survey_has_responses",
        );
      if (existing.anonymous !== input.anonymous)
        throw conflict(
          `${responses} student${responses === 1 ? " has" : "s have"} responded ` +
            `${existing.anonymous ? "anonymously" : "with their names"}; that cannot change now.`,
          "survey_anonymity_locked",
        );
    }
    const settings = {
      position: input.position,
      required: input.required,
      anonymous: input.anonymous,
      closesAt: input.closesAt === null ? null : new Date(input.closesAt),
    };
    // With responses the snapshot stays: they answered its items, even if the file has changed since.
    const content = installed.survey as object;
    await tx.placementSurvey.upsert({
      where: { resourceLinkId: placementId },
      create: { resourceLinkId: placementId, surveyId: input.surveyId, content, ...settings },
      update: responses > 0 ? settings : { surveyId: input.surveyId, content, ...settings },
    });
  });
  return (await surveySettings(db, placementId))!;
}

/** Removes the survey; with responses only when `confirm` (they are deleted with it). */
export async function deleteSurvey(db: Db, placementId: string, confirm: boolean): Promise<void> {
  await db.$transaction(async (tx) => {
    await lockSurvey(tx, placementId);
    const existing = await tx.placementSurvey.findUnique({ where: { resourceLinkId: placementId } });
    if (!existing) throw notFound("This placement has no survey.");
    const responses = await responseCount(tx, placementId);
    if (responses > 0 && !confirm)
      throw conflict(
        `${responses} student${responses === 1 ? " has" : "s have"} responded; removing the survey deletes ` +
          "their responses. Send the request again with ?confirm=1 to do so.",
        "survey_has_responses",
      );
    await tx.surveyResponse.deleteMany({ where: { resourceLinkId: placementId } });
    await tx.surveyCompletion.deleteMany({ where: { resourceLinkId: placementId } });
    await tx.placementSurvey.delete({ where: { resourceLinkId: placementId } });
  });
}

const isClosed = (closesAt: Date | null, now = new Date()) => closesAt !== null && closesAt <= now;

async function hasSubmittedAttempt(db: Db | Tx, placementId: string, userId: string): Promise<boolean> {
  const n = await db.attempt.count({ where: { resourceLinkId: placementId, userId, status: "submitted" } });
  return n > 0;
}

/** What the caller sees of the placement's survey: the survey and its rules, and (named) their own answers. */
export async function surveyView(db: Db, auth: Auth, placementId: string): Promise<SurveyView> {
  const row = await db.placementSurvey.findUnique({ where: { resourceLinkId: placementId } });
  if (!row)
    return {
      survey: null,
      position: null,
      required: false,
      anonymous: false,
      closesAt: null,
      responded: false,
      open: false,
      needsSubmittedAttempt: false,
      myAnswers: null,
    };
  const completion = await db.surveyCompletion.findUnique({
    where: { resourceLinkId_userId: { resourceLinkId: placementId, userId: auth.userId } },
  });
  const responded = completion !== null;
  const mine =
    responded && !row.anonymous
      ? await db.surveyResponse.findUnique({
          where: { resourceLinkId_userId: { resourceLinkId: placementId, userId: auth.userId } },
          select: { answers: true },
        })
      : null;
  return {
    survey: SurveySchema.parse(row.content),
    position: row.position,
    required: row.required,
    anonymous: row.anonymous,
    closesAt: row.closesAt?.toISOString() ?? null,
    responded,
    open: !isClosed(row.closesAt) && (!row.anonymous || !responded),
    needsSubmittedAttempt:
      row.position === "after" && auth.role === "student" && !(await hasSubmittedAttempt(db, placementId, auth.userId)),
    myAnswers: row.anonymous ? null : ((mine?.answers as SurveyAnswers | undefined) ?? null),
  };
}

/** A Fisher-Yates shuffle with a cryptographic source: the new order must not be predictable. */
function shuffled<T>(xs: readonly T[]): T[] {
  const out = [...xs];
  for (let i = out.length - 1; i > 0; i--) {
    const j = randomInt(0, i + 1);
    [out[i], out[j]] = [out[j]!, out[i]!];
  }
  return out;
}

/**
 * An anonymous response, in the transaction that records the completion. Every anonymous response of the placement
 * is written again, in a random order and with new ids, so that all of them carry this transaction's id (Postgres's
 * xmin) and none keeps a place in the table that follows the order of the completions.
 */
async function insertAnonymous(tx: Tx, placementId: string, answers: SurveyAnswers): Promise<void> {
  const others = await tx.surveyResponse.findMany({
    where: { resourceLinkId: placementId, userId: null },
    select: { answers: true },
  });
  await tx.surveyResponse.deleteMany({ where: { resourceLinkId: placementId, userId: null } });
  const all = shuffled([...others.map((o) => o.answers as SurveyAnswers), answers]);
  await tx.surveyResponse.createMany({
    data: all.map((a) => ({ resourceLinkId: placementId, userId: null, updatedAt: null, answers: a })),
  });
}

/** A student's response: checked against the attached survey, then stored as the survey's kind says. */
export async function respond(db: Db, auth: Auth, placementId: string, sent: SurveyAnswers): Promise<SurveyView> {
  await db.$transaction(async (tx) => {
    await lockSurvey(tx, placementId);
    const row = await tx.placementSurvey.findUnique({ where: { resourceLinkId: placementId } });
    if (!row) throw notFound("This quiz has no survey.");
    if (isClosed(row.closesAt))
      throw conflict("This survey has closed; answers can no longer be sent.", "survey_closed");
    if (row.position === "after" && !(await hasSubmittedAttempt(tx, placementId, auth.userId)))
      throw conflict(
        "This survey is for after the quiz: submit an attempt first, then answer it.",
        "survey_after_quiz",
      );
    const survey: Survey = SurveySchema.parse(row.content);
    const answers = checkAnswers(survey, sent);
    const key = { resourceLinkId: placementId, userId: auth.userId };
    const completed = await tx.surveyCompletion.findUnique({ where: { resourceLinkId_userId: key } });
    if (row.anonymous) {
      if (completed)
        throw conflict(
          "You have already responded to this anonymous survey; it cannot be changed, as nothing links it to you.",
          "already_responded",
        );
      await tx.surveyCompletion.create({ data: key });
      await insertAnonymous(tx, placementId, answers);
    } else {
      const now = new Date();
      await tx.surveyResponse.upsert({
        where: { resourceLinkId_userId: key },
        create: { ...key, answers, updatedAt: now },
        update: { answers, updatedAt: now },
      });
      if (!completed) await tx.surveyCompletion.create({ data: key });
    }
  });
  return surveyView(db, auth, placementId);
}

/**
 * Refuses to start an attempt while the placement's required "before" survey is unanswered by this student. A closed
 * survey no longer holds anyone back: they could not answer it.
 */
export async function assertSurveyAllowsStart(db: Db, placementId: string, userId: string): Promise<void> {
  const row = await db.placementSurvey.findUnique({
    where: { resourceLinkId: placementId },
    select: { position: true, required: true, closesAt: true },
  });
  if (!row || row.position !== "before" || !row.required || isClosed(row.closesAt)) return;
  const done = await db.surveyCompletion.findUnique({
    where: { resourceLinkId_userId: { resourceLinkId: placementId, userId } },
  });
  if (!done)
    throw conflict("Answer the survey of this quiz first: it is required before you start.", "survey_required");
}
