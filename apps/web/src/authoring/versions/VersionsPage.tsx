// Placeholder until the versions page lands (owner: the authoring API helper).
export default function VersionsPage(_: { quizId: string }) {
  return null;
}
