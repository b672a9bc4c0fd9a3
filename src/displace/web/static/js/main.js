// Entry point: wires the four views and opens ?riddle=NAME at once.

import { getJSON } from "./api.js";
import { app, toast } from "./app.js";
import { initOpen } from "./open.js";
import { initDraw } from "./draw.js";
import { initSolve } from "./solve.js";
import { initPlay } from "./play.js";

async function start() {
  for (const b of document.querySelectorAll("#tabs button")) {
    b.addEventListener("click", () => {
      if ((b.dataset.view === "solve" || b.dataset.view === "play") && !app.riddle) {
        toast("open or draw a riddle first");
        return;
      }
      app.show(b.dataset.view);
    });
  }
  initOpen();
  initDraw();
  await initSolve();
  initPlay();
  const params = new URLSearchParams(location.search);
  const name = params.get("riddle");
  const view = params.get("view");
  if (name) {
    try {
      app.open(await getJSON(`/api/riddles/${name}`), name, ["play", "draw"].includes(view) ? view : "solve");
      if (view === "draw") app.emit("edit", app.riddle);
    } catch (e) {
      toast(e.message, true);
      app.show("open");
    }
  } else if (view === "draw") {
    app.show("draw");
  }
  document.body.dataset.ready = "true";
}

start();
