// A launch, from the platform's form_post to a signed-in session and the page it opens. Everything that can refuse
// a launch runs first and writes nothing (Security Framework 5.1.3, LTI core 1.3 section 5); only then is the login
// consumed (a nonce is good once), the user, course and enrollment saved through createSession (the same session
// the development sign-in makes), and the placement created or found.
import type { CourseRole } from "@volumevisual/quiz-schema";
import type { Config } from "../config.ts";
import type { Db } from "../db/client.ts";
import { retryOnUniqueViolation } from "../db/retry.ts";
import { createSession, type CreatedSession } from "../auth/session.ts";
import { LaunchError, displayNameOf, type Launch } from "./claims.ts";
import { findContent, requestedContent, type LinkContent, type QuizRefusal } from "./content.ts";
import { deepLinkToken, linkSetupToken } from "./deep-linking.ts";
import { learnFrameOrigins } from "./frame-ancestors.ts";
import { mapRoles } from "./roles.ts";
import { verifyIdToken } from "./validate.ts";

export interface LoginRecord {
  state: string;
  nonce: string;
  targetLinkUri: string;
  loginHint: string;
  messageHint: string | null;
  deploymentHint: string | null;
  storageTarget: string | null;
  usedAt: Date | null;
  expiresAt: Date;
  platform: { id: string; issuer: string; clientId: string; jwksUrl: string; authUrl: string };
}

/** The login a form_post's `state` names: unknown, expired and used states are refused here. */
export async function loginFor(db: Db, state: unknown): Promise<LoginRecord> {
  if (typeof state !== "string" || state === "")
    throw new LaunchError("missing_state", "The LMS sent the launch without the state of its login.");
  const row = await db.ltiLogin.findUnique({
    where: { state },
    include: { platform: { select: { id: true, issuer: true, clientId: true, jwksUrl: true, authUrl: true } } },
  });
  if (!row || row.expiresAt.getTime() < Date.now())
    throw new LaunchError(
      "unknown_state",
      "This launch does not belong to a login VolumeVisual started (or it took longer than 10 minutes).",
      "Open the activity again from your course.",
    );
  if (row.usedAt)
    throw new LaunchError(
      "replayed",
      "This launch was already used; a launch can be used only once.",
      "Open the activity again from your course.",
    );
  return row;
}

export interface LaunchResult {
  session: CreatedSession;
  launch: Launch;
  role: CourseRole;
  /** Where the browser goes next (a path on this server). */
  target: string;
  courseId: string;
  placementId: string | null;
}

interface Resolved {
  existing: { id: string; kind: "quiz" | "study"; quizId: string | null; datasetId: string | null } | null;
  content: LinkContent | null;
}

async function resolveLink(db: Db, config: LaunchConfig, launch: Launch): Promise<Resolved> {
  const rl = launch.resourceLink;
  if (!rl) return { existing: null, content: null };
  const course = await db.course.findUnique({
    where: {
      issuer_clientId_deploymentId_contextId: {
        issuer: launch.issuer,
        clientId: launch.clientId,
        deploymentId: launch.deploymentId,
        contextId: launch.context.id,
      },
    },
    select: { id: true },
  });
  const existing = course
    ? await db.resourceLink.findUnique({
        where: { courseId_resourceLinkId: { courseId: course.id, resourceLinkId: rl.id } },
        select: { id: true, kind: true, quizId: true, datasetId: true },
      })
    : null;
  if (existing) return { existing, content: null };
  const wanted = requestedContent(launch.custom, launch.targetLinkUri);
  if (!wanted) return { existing: null, content: null };
  const refusal: { reason?: QuizRefusal } = {};
  const content = await findContent(db, config, wanted, course?.id ?? null, refusal);
  if (!content) throw contentRefused(wanted, refusal.reason ?? "missing");
  return { existing: null, content };
}

/** The error page's words for a link whose quiz or data set this course cannot open. */
export function contentRefused(wanted: { quizId?: string; datasetId?: string }, reason: QuizRefusal): LaunchError {
  if (wanted.quizId && reason === "other_course")
    return new LaunchError(
      "unknown_content",
      `This link opens the quiz "${wanted.quizId}", which belongs to another course: a course's own quizzes open only in that course.`,
      "Ask your instructor to duplicate the quiz into this course and link the copy.",
      403,
    );
  if (wanted.quizId && reason === "unpublished")
    return new LaunchError(
      "unknown_content",
      `This link opens the quiz "${wanted.quizId}", which has not been published yet.`,
      "Ask your instructor to publish the quiz, then open the link again.",
      409,
    );
  return new LaunchError(
    "unknown_content",
    `This link opens ${wanted.quizId ? `the quiz "${wanted.quizId}"` : `the data set "${wanted.datasetId ?? ""}"`}, which is not installed on this VolumeVisual server.`,
    "Ask your instructor to pick the activity again.",
    404,
  );
}

export type LaunchConfig = Pick<Config, "DATASETS_ROOT" | "DATA_DIR">;

export async function completeLaunch(
  db: Db,
  config: LaunchConfig,
  login: LoginRecord,
  idToken: string,
): Promise<LaunchResult> {
  const { launch, deployment } = await verifyIdToken(db, idToken, login);
  const role = mapRoles(launch.roles);
  if (launch.messageType === "LtiDeepLinkingRequest" && role !== "instructor")
    throw new LaunchError(
      "not_instructor",
      "Only instructors can add VolumeVisual activities to a course.",
      "Your LMS did not say you teach this course; ask an instructor to add the activity.",
      403,
    );
  const resolved = await resolveLink(db, config, launch);

  // Nothing above wrote anything. From here the launch is accepted.
  const consumed = await db.ltiLogin.updateMany({
    where: { state: login.state, usedAt: null, expiresAt: { gt: new Date() } },
    data: { usedAt: new Date() },
  });
  if (consumed.count !== 1)
    throw new LaunchError(
      "replayed",
      "This launch was already used; a launch can be used only once.",
      "Open the activity again from your course.",
    );

  const session = await createSession(db, {
    // The registration whose key verified this token (verifyIdToken checked iss and aud against it).
    registration: { issuer: launch.issuer, clientId: launch.clientId },
    user: {
      subject: launch.subject,
      displayName: displayNameOf(launch.user, launch.subject),
      ...(launch.user.email !== undefined && { email: launch.user.email }),
    },
    course: {
      deploymentId: launch.deploymentId,
      contextId: launch.context.id,
      title: launch.context.title ?? launch.context.label ?? "Course",
      ...(launch.context.label !== undefined && { label: launch.context.label }),
    },
    role,
  });
  const courseId = session.courseId;
  await learnFrameOrigins(db, login.platform.id, launch);
  await db.ltiContext.upsert({
    where: { courseId },
    create: { courseId, deploymentId: deployment.id, membershipsUrl: launch.nrps?.context_memberships_url ?? null },
    update: {
      deploymentId: deployment.id,
      ...(launch.nrps && { membershipsUrl: launch.nrps.context_memberships_url }),
    },
  });

  if (launch.messageType === "LtiDeepLinkingRequest") {
    const token = await deepLinkToken(db, { launch, platformId: login.platform.id, courseId, userId: session.userId });
    return {
      session,
      launch,
      role,
      target: `/lti/deep-link?t=${encodeURIComponent(token)}`,
      courseId,
      placementId: null,
    };
  }

  const rl = launch.resourceLink!;
  let placement = resolved.existing;
  if (!placement && resolved.content) {
    const c = resolved.content;
    placement = await retryOnUniqueViolation(() =>
      db.resourceLink.upsert({
        where: { courseId_resourceLinkId: { courseId, resourceLinkId: rl.id } },
        create: {
          courseId,
          resourceLinkId: rl.id,
          kind: c.kind,
          title: rl.title ?? c.title,
          quizId: c.kind === "quiz" ? c.quizId : null,
          datasetId: c.kind === "study" ? c.datasetId : null,
        },
        update: {},
        select: { id: true, kind: true, quizId: true, datasetId: true },
      }),
    );
  }
  if (!placement) {
    if (role === "instructor") {
      const token = await linkSetupToken(db, {
        courseId,
        userId: session.userId,
        resourceLinkId: rl.id,
        title: rl.title ?? "",
        ags: launch.ags,
      });
      return {
        session,
        launch,
        role,
        target: `/lti/link-setup?t=${encodeURIComponent(token)}`,
        courseId,
        placementId: null,
      };
    }
    return { session, launch, role, target: "/lti/pending", courseId, placementId: null };
  }
  if (launch.ags) await saveAgsEndpoints(db, placement.id, launch.ags);
  return { session, launch, role, target: targetOf(placement, role), courseId, placementId: placement.id };
}

/** AGS 2.0 section 3.1: remember where this link's line items live (the claim may change between launches). */
export async function saveAgsEndpoints(
  db: Db,
  placementId: string,
  ags: { scope: string[]; lineitems?: string | undefined; lineitem?: string | undefined },
): Promise<void> {
  const data = {
    lineItemsUrl: ags.lineitems ?? null,
    scopes: ags.scope,
    ...(ags.lineitem !== undefined && { lineItemUrl: ags.lineitem }),
  };
  await retryOnUniqueViolation(() =>
    db.ltiResourceLinkServices.upsert({
      where: { resourceLinkId: placementId },
      create: { resourceLinkId: placementId, ...data, lineItemUrl: ags.lineitem ?? null },
      update: data,
    }),
  );
}

/** The page a placement opens: students take the quiz or explore the data set; staff see the quiz's settings. */
export function targetOf(
  placement: { id: string; kind: "quiz" | "study"; datasetId: string | null },
  role: CourseRole,
): string {
  if (placement.kind === "study") return `/study/${encodeURIComponent(placement.datasetId ?? "")}`;
  return role === "student" ? `/quiz/${placement.id}` : `/placements/${placement.id}/settings`;
}
