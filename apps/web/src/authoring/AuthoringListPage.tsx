// Placeholder until the authoring list page lands (owner: the editor helper).
export default function AuthoringListPage() {
  return null;
}
