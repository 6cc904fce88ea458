// What the test LMS knows: the tool registered with it, courses, people, groups and group sets (Course Groups
// Service 1.0), links (resource links made from the tool's deep-linking responses), line items, the scores it
// accepted, and the launches in flight.
import { randomUUID } from "node:crypto";

export const ROLE = {
  learner: "http://purl.imsglobal.org/vocab/lis/v2/membership#Learner",
  instructor: "http://purl.imsglobal.org/vocab/lis/v2/membership#Instructor",
  ta: "http://purl.imsglobal.org/vocab/lis/v2/membership/Instructor#TeachingAssistant",
} as const;

export interface LmsUser {
  id: string;
  name: string;
  givenName: string;
  familyName: string;
  email: string;
}

export interface LmsCourse {
  id: string;
  title: string;
  label: string;
  /** user id -> LTI roles in this course */
  members: Map<string, string[]>;
  groupSets: LmsGroupSet[];
  groups: LmsGroup[];
}

export interface LmsGroupSet {
  id: string;
  name: string;
}

export interface LmsGroup {
  id: string;
  name: string;
  /** The sets it belongs to (Course Groups Service 1.0 `set_ids`); empty for a group in none. */
  setIds: string[];
  /** User ids. */
  members: Set<string>;
}

export interface LmsLink {
  id: string;
  courseId: string;
  title: string;
  url: string;
  custom: Record<string, string>;
  lineItemId: string | null;
}

export interface LmsLineItem {
  id: string;
  courseId: string;
  scoreMaximum: number;
  label: string;
  resourceId?: string;
  resourceLinkId?: string;
  tag?: string;
}

export interface LmsScore {
  lineItemId: string;
  userId: string;
  scoreGiven?: number;
  scoreMaximum?: number;
  activityProgress: string;
  gradingProgress: string;
  timestamp: string;
  receivedAt: Date;
}

export interface ToolRegistration {
  clientId: string;
  deploymentId: string;
  loginUrl: string;
  redirectUris: string[];
  jwksUrl: string;
  targetLinkUri: string;
  deepLinkUrl: string;
  scopes: string[];
  /** How it came: by dynamic registration, or set up by a test directly. */
  via: "dynamic" | "manual";
}

export interface PendingLaunch {
  id: string;
  userId: string;
  courseId: string;
  kind: "resource" | "deep-link";
  linkId: string | null;
  targetLinkUri: string;
  createdAt: number;
}

export class LmsModel {
  tool: ToolRegistration | null = null;
  readonly users = new Map<string, LmsUser>();
  readonly courses = new Map<string, LmsCourse>();
  readonly links = new Map<string, LmsLink>();
  readonly lineItems = new Map<string, LmsLineItem>();
  readonly scores: LmsScore[] = [];
  readonly launches = new Map<string, PendingLaunch>();
  /** Every score POST that reached the score endpoint, accepted or not (for "never resent" checks). */
  readonly scoreRequests: { at: Date; status: number }[] = [];
  readonly tokenRequests: { at: Date; ok: boolean; scopes: string[] }[] = [];
  jwksRequests = 0;
  readonly deepLinkResponses: { at: Date; items: unknown[]; data: unknown }[] = [];
  readonly errors: string[] = [];

  addUser(name: string, email = `${name.toLowerCase().replace(/\s+/g, ".")}@lms.test`): LmsUser {
    const [givenName = name, ...rest] = name.split(" ");
    const user = { id: `u-${randomUUID()}`, name, givenName, familyName: rest.join(" "), email };
    this.users.set(user.id, user);
    return user;
  }

  addCourse(title: string, label = title.slice(0, 8).toUpperCase()): LmsCourse {
    const course: LmsCourse = {
      id: `c-${randomUUID()}`,
      title,
      label,
      members: new Map<string, string[]>(),
      groupSets: [],
      groups: [],
    };
    this.courses.set(course.id, course);
    return course;
  }

  enroll(course: LmsCourse, user: LmsUser, roles: string[]): void {
    course.members.set(user.id, roles);
  }

  addGroupSet(course: LmsCourse, name: string): LmsGroupSet {
    const set = { id: `gs-${randomUUID()}`, name };
    course.groupSets.push(set);
    return set;
  }

  addGroup(course: LmsCourse, name: string, sets: LmsGroupSet[] = [], members: LmsUser[] = []): LmsGroup {
    const group = {
      id: `g-${randomUUID()}`,
      name,
      setIds: sets.map((s) => s.id),
      members: new Set(members.map((m) => m.id)),
    };
    course.groups.push(group);
    return group;
  }

  addLink(courseId: string, link: Omit<LmsLink, "id" | "courseId">): LmsLink {
    const l = { ...link, id: `rl-${randomUUID()}`, courseId };
    this.links.set(l.id, l);
    return l;
  }

  addLineItem(item: Omit<LmsLineItem, "id">): LmsLineItem {
    const li = { ...item, id: randomUUID() };
    this.lineItems.set(li.id, li);
    return li;
  }

  /** The grade the gradebook shows: the score with the latest timestamp (AGS 2.0 section 3.4.x, ordering). */
  grade(lineItemId: string, userId: string): LmsScore | null {
    const mine = this.scores.filter((s) => s.lineItemId === lineItemId && s.userId === userId);
    return mine.sort((a, b) => a.timestamp.localeCompare(b.timestamp)).at(-1) ?? null;
  }
}
