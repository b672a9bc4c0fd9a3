// The server's API, as promises. Errors carry the server's message and problems.

export class ApiError extends Error {
  constructor(status, body) {
    super(body?.message || `HTTP ${status}`);
    this.status = status;
    this.problems = body?.problems || [];
  }
}

async function answer(res) {
  if (res.ok) return res;
  let body = null;
  try { body = await res.json(); } catch { /* not JSON */ }
  throw new ApiError(res.status, body);
}

export async function getJSON(path) {
  return (await answer(await fetch(path))).json();
}

export async function postJSON(path, body) {
  const res = await fetch(path, {
    method: "POST",
    headers: { "Content-Type": "application/json" },
    body: typeof body === "string" ? body : JSON.stringify(body),
  });
  return (await answer(res)).json();
}

export async function postBlob(path, body) {
  const res = await fetch(path, {
    method: "POST",
    headers: { "Content-Type": "application/json" },
    body: JSON.stringify(body),
  });
  return (await answer(res)).blob();
}

export async function del(path) {
  return (await answer(await fetch(path, { method: "DELETE" }))).json();
}

/** Offer `blob` as a file download called `name`. */
export function download(name, blob) {
  const url = URL.createObjectURL(blob);
  const a = document.createElement("a");
  a.href = url; a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

export function jsonBlob(value) {
  return new Blob([JSON.stringify(value, null, 2) + "\n"], { type: "application/json" });
}

/** A file name from a riddle name. */
export function fileStem(name) {
  return (name || "riddle").replace(/[^A-Za-z0-9._-]+/g, "-").replace(/^-+|-+$/g, "") || "riddle";
}
