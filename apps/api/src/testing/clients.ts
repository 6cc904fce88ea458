// Test clients for the API: a signed-in browser (the dev sign-in, or a session made directly with createSession
// for courses other than the demo course) that sends the session cookie and JSON, as the web app does.
import type { CourseRole } from "@volumevisual/quiz-schema";
import { createSession, type SessionIdentity } from "../auth/session.ts";
import type { TestServer } from "./test-server.ts";

export interface Reply<T = unknown> {
  status: number;
  body: T;
  headers: Headers;
}

export interface Client {
  userId: string;
  courseId: string;
  role: CourseRole | null;
  cookie: string | null;
  call<T = unknown>(method: string, path: string, body?: unknown): Promise<Reply<T>>;
}

function client(server: TestServer, cookie: string | null, who: Omit<Client, "call" | "cookie">): Client {
  return {
    ...who,
    cookie,
    async call<T>(method: string, path: string, body?: unknown): Promise<Reply<T>> {
      const headers: Record<string, string> = {};
      if (cookie) headers["cookie"] = cookie;
      if (body !== undefined) headers["content-type"] = "application/json";
      const res = await server.fetch(path, {
        method,
        headers,
        ...(body !== undefined && { body: JSON.stringify(body) }),
      });
      // Binary replies (PNG, volume files) are kept as text: callers of those look at the status and headers.
      const json = /json/.test(res.headers.get("content-type") ?? "");
      const text = await res.text();
      return {
        status: res.status,
        body: (text && json ? JSON.parse(text) : text || undefined) as T,
        headers: res.headers,
      };
    },
  };
}

export const anonymous = (server: TestServer) => client(server, null, { userId: "", courseId: "", role: null });

/** Signs in through POST /api/dev/sign-in, as the sign-in page does. */
export async function devSignIn(server: TestServer, name: string, role: CourseRole): Promise<Client> {
  const res = await server.fetch("/api/dev/sign-in", {
    method: "POST",
    headers: { "content-type": "application/json" },
    body: JSON.stringify({ name, role }),
  });
  if (res.status !== 201) throw new Error(`dev sign-in failed: ${res.status} ${await res.text()}`);
  const setCookie = res.headers.get("set-cookie") ?? "";
  const cookie = setCookie.split(";")[0] ?? "";
  const info = (await res.json()) as { user: { id: string }; course: { id: string } };
  return client(server, cookie, { userId: info.user.id, courseId: info.course.id, role });
}

/** A session in any course, made the way an LTI launch will make it. */
export async function sessionFor(server: TestServer, identity: SessionIdentity): Promise<Client> {
  const s = await createSession(server.ctx.db(), identity);
  return client(server, `vv_session=${s.token}`, { userId: s.userId, courseId: s.courseId, role: s.role });
}
