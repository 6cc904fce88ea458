// The test LMS's pages: a course page with its links, the page that embeds a launch in an iframe and answers
// platform storage messages (LTI Client Side postMessages and Platform Storage: lti.capabilities, lti.put_data,
// lti.get_data, keyed by the sender's origin), auto-submitted form posts, and the dynamic registration host page.
const esc = (s: string) => s.replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`);

export function page(title: string, body: string): string {
  return `<!doctype html><html lang="en"><head><meta charset="utf-8"><link rel="icon" href="data:,"><title>${esc(title)} · Test LMS</title>
<style>body{font-family:system-ui,sans-serif;margin:16px} iframe{width:100%;height:720px;border:1px solid #888}</style>
</head><body><header><strong>Test LMS</strong></header>${body}</body></html>`;
}

/** Security Framework 5.1.1.3: the authentication response, auto-posted to the tool's redirect URI. */
export function autoPost(action: string, fields: Record<string, string>, title = "Launching"): string {
  const inputs = Object.entries(fields)
    .map(([k, v]) => `<input type="hidden" name="${esc(k)}" value="${esc(v)}">`)
    .join("");
  return page(
    title,
    `<form id="f" method="post" action="${esc(action)}">${inputs}<noscript><button>Continue</button></noscript></form>
<script>document.getElementById("f").submit();</script>`,
  );
}

const STORAGE_HANDLER = `
var store = {};
window.lmsStorageLog = [];
window.addEventListener("message", function (event) {
  var d = event.data;
  if (!d || typeof d !== "object" || typeof d.subject !== "string" || d.subject.indexOf("lti.") !== 0) return;
  if (/\\.response$/.test(d.subject)) return;
  window.lmsStorageLog.push({ subject: d.subject, key: d.key, origin: event.origin });
  var reply = { subject: d.subject + ".response", message_id: d.message_id };
  if (d.subject === "lti.capabilities") {
    reply.supported_messages = [
      { subject: "lti.capabilities" },
      { subject: "lti.put_data", frame: "_parent" },
      { subject: "lti.get_data", frame: "_parent" },
    ];
  } else if (d.subject === "lti.put_data") {
    if (typeof d.key !== "string" || d.value === undefined) reply.error = { code: "bad_request", message: "key and value are required" };
    else { store[event.origin + " " + d.key] = d.value; reply.key = d.key; reply.value = d.value; }
  } else if (d.subject === "lti.get_data") {
    reply.key = d.key;
    var k = event.origin + " " + d.key;
    if (k in store) reply.value = store[k];
    else reply.error = { code: "not_found", message: "no such key" };
  } else {
    reply.error = { code: "unsupported_subject", message: "unsupported subject" };
  }
  event.source.postMessage(reply, event.origin);
});`;

/** The launch embedded in an iframe, with this page as the platform storage frame ("_parent") unless `storage` is off. */
export function iframeLaunch(title: string, loginUrl: string, storage = true): string {
  return page(
    title,
    `<h1>${esc(title)}</h1><iframe name="tool" title="VolumeVisual" src="${esc(loginUrl)}"></iframe>
${storage ? `<script>${STORAGE_HANDLER}</script>` : ""}`,
  );
}

export function registrationHost(registerUrl: string): string {
  return page(
    "Register a tool",
    `<h1>Register a tool</h1><p id="status" role="status">Registering…</p>
<iframe name="registration" title="Tool registration" src="${esc(registerUrl)}"></iframe>
<script>
window.addEventListener("message", function (event) {
  if (event.data && event.data.subject === "org.imsglobal.lti.close") {
    document.getElementById("status").textContent = "Tool registration closed";
    document.querySelector("iframe").remove();
  }
});
</script>`,
  );
}

export interface CourseLinkView {
  id: string;
  title: string;
  launchHref: string;
  grade: string;
}

export function coursePage(title: string, links: CourseLinkView[], deepLinkHref: string | null): string {
  const rows = links
    .map(
      (l) =>
        `<li><a href="${esc(l.launchHref)}">${esc(l.title)}</a> <span data-grade="${esc(l.id)}">${esc(l.grade)}</span></li>`,
    )
    .join("");
  return page(
    title,
    `<h1>${esc(title)}</h1><ul aria-label="Course links">${rows}</ul>${
      deepLinkHref ? `<p><a href="${esc(deepLinkHref)}">Add a VolumeVisual activity</a></p>` : ""
    }`,
  );
}
