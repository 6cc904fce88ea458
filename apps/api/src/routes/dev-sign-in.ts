// The development sign-in: pick a name and a role in the demo course. On for `npm start`, off in
// production unless DEV_SIGNIN=on (config.devSignIn); when off, these routes answer 404 as if they did not exist.
import {
  DevSignInInfoSchema,
  DevSignInRequestSchema,
  SessionInfoSchema,
  type CourseRole,
} from "@volumevisual/quiz-schema";
import { Router } from "express";
import { isHttps, setSessionCookie } from "../auth/cookies.ts";
import { DEMO_COURSE, devSignIn } from "../auth/demo-course.ts";
import type { AppContext } from "../context.ts";
import { defineRoute } from "../http/api-route.ts";
import { notFound } from "../http/errors.ts";
import { sessionInfo } from "./session.ts";
import "./api-schemas.ts";

const ROLES: CourseRole[] = ["student", "ta", "instructor"];

export function devSignInRoutes(ctx: AppContext): Router {
  const router = Router();
  const assertOn = () => {
    if (!ctx.config.devSignIn) throw notFound("The development sign-in is off (set DEV_SIGNIN=on to use it).");
  };
  defineRoute(ctx, router, {
    method: "get",
    path: "/dev/sign-in",
    tag: "session",
    summary: "Whether the development sign-in is on, its demo course, and who is signed in (if anyone)",
    description: "Always 200, so that the sign-in page can ask without a failed request.",
    access: "public",
    responses: { 200: DevSignInInfoSchema },
    handler: ({ auth }) => {
      const session = auth ? sessionInfo(auth) : null;
      return {
        status: 200 as const,
        body: ctx.config.devSignIn
          ? { enabled: true, course: { title: DEMO_COURSE.title }, roles: ROLES, session }
          : { enabled: false, course: null, roles: [], session },
      };
    },
  });
  defineRoute(ctx, router, {
    method: "post",
    path: "/dev/sign-in",
    tag: "session",
    summary: "Sign in to the demo course with a name and a role (development only)",
    description: "Creates the same kind of session an LTI launch creates, and sets the session cookie.",
    access: "public",
    body: DevSignInRequestSchema,
    responses: { 201: SessionInfoSchema },
    errors: [404],
    handler: async ({ body, req, res }) => {
      assertOn();
      const db = ctx.db();
      const session = await devSignIn(db, body.name, body.role);
      setSessionCookie(res, session.token, session.expiresAt, isHttps(req, ctx.config.PUBLIC_URL));
      return {
        status: 201 as const,
        body: sessionInfo({
          ...session,
          displayName: body.name.trim(),
          courseTitle: DEMO_COURSE.title,
        }),
      };
    },
  });
  return router;
}
