// Who am I, and sign out. Sign-in itself is the LTI launch (lti/launch.ts) or, in development, routes/dev-sign-in.ts.
import { SessionInfoSchema, type SessionInfo } from "@volumevisual/quiz-schema";
import { Router } from "express";
import { clearSessionCookie, isHttps } from "../auth/cookies.ts";
import { deleteSession, type Auth } from "../auth/session.ts";
import type { AppContext } from "../context.ts";
import { defineRoute } from "../http/api-route.ts";
import "./api-schemas.ts";

const ALL = ["student", "ta", "instructor"] as const;

export function sessionInfo(
  auth: Pick<Auth, "userId" | "displayName" | "courseId" | "courseTitle" | "role" | "expiresAt">,
): SessionInfo {
  return {
    user: { id: auth.userId, displayName: auth.displayName },
    course: { id: auth.courseId, title: auth.courseTitle },
    role: auth.role,
    expiresAt: auth.expiresAt.toISOString(),
  };
}

export function sessionRoutes(ctx: AppContext): Router {
  const router = Router();
  defineRoute(ctx, router, {
    method: "get",
    path: "/session",
    tag: "session",
    summary: "The signed-in user, course and role",
    access: ALL,
    responses: { 200: SessionInfoSchema },
    handler: ({ auth }) => ({ status: 200 as const, body: sessionInfo(auth) }),
  });
  defineRoute(ctx, router, {
    method: "delete",
    path: "/session",
    tag: "session",
    summary: "Sign out: ends this session",
    access: ALL,
    responses: { 204: null },
    handler: async ({ auth, req, res }) => {
      await deleteSession(ctx.db(), auth.sessionId);
      clearSessionCookie(res, isHttps(req, ctx.config.PUBLIC_URL));
      return { status: 204 as const, body: undefined };
    },
  });
  return router;
}
