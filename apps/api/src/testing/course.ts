// A course of its own for one test file, with the shipped paper quiz placed in it, so that tests can change
// settings and accommodations without touching each other (they share one database).
import { randomUUID } from "node:crypto";
import type { CourseRole } from "@volumevisual/quiz-schema";
import { sessionFor, type Client } from "./clients.ts";
import type { TestServer } from "./test-server.ts";

export const TEST_ISSUER = "https://lms.test.example";
/** Sessions made directly by tests, as a launch through one registration of TEST_ISSUER would make them. */
export const TEST_REGISTRATION = { issuer: TEST_ISSUER, clientId: "test-client" } as const;
export const PAPER_QUIZ = "volumevisual-paper";

export interface TestCourse {
  courseId: string;
  placementId: string;
  instructor: Client;
  /** Signs in a member of this course (a new user per name). */
  member(name: string, role: CourseRole): Promise<Client>;
}

export async function testCourse(server: TestServer, label: string): Promise<TestCourse> {
  const contextId = `${label}-${randomUUID()}`;
  const course = { deploymentId: "test", contextId, title: `Test course ${label}` };
  const member = (name: string, role: CourseRole) =>
    sessionFor(server, {
      registration: TEST_REGISTRATION,
      user: { subject: `${contextId}:${name}`, displayName: name },
      course,
      role,
    });
  const instructor = await member("Ina Instructor", "instructor");
  const placement = await server.ctx.db().resourceLink.create({
    data: { courseId: instructor.courseId, resourceLinkId: "quiz-1", kind: "quiz", title: "", quizId: PAPER_QUIZ },
  });
  return { courseId: instructor.courseId, placementId: placement.id, instructor, member };
}
