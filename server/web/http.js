// Requests to the /v1 API; a failed answer throws its problem as an ApiProblem.

export class ApiProblem extends Error {
  constructor(problem) {
    super(problem.detail || problem.title);
    this.problem = problem;
  }
}

function parseJson(text) {
  try {
    return text ? JSON.parse(text) : null;
  } catch {
    return null; // not JSON
  }
}

// One request; a failed answer throws its problem+json as an ApiProblem. Returns the body text and its type.
export async function send(method, path, body, { contentType = 'application/json', accept, signal } = {}) {
  let res;
  try {
    const headers = body === undefined ? {} : { 'Content-Type': contentType };
    if (accept) headers.Accept = accept;
    res = await fetch(path, {
      method,
      headers,
      body: body === undefined ? undefined : typeof body === 'string' ? body : JSON.stringify(body),
      signal,
    });
  } catch (e) {
    if (e.name === 'AbortError') throw e;
    throw new ApiProblem({ title: 'The server could not be reached', detail: String(e.message || e) });
  }
  const text = await res.text();
  if (!res.ok) {
    const json = parseJson(text);
    throw new ApiProblem(json && typeof json === 'object' ? json : { status: res.status, title: res.statusText, detail: text });
  }
  return { text, type: res.headers.get('Content-Type') || '' };
}

export async function api(method, path, body, contentType = 'application/json', signal) {
  return parseJson((await send(method, path, body, { contentType, signal })).text);
}
