let i = 0;
let timer = null;
const img = document.getElementById("frame");
const slider = document.getElementById("slider");
const label = document.getElementById("label");
function name(k) { return "frame-" + String(k).padStart(DIGITS, "0") + ".svg"; }
function show(k) {
  if (N === 0) { label.textContent = "no frames"; return; }
  i = Math.max(0, Math.min(N - 1, k));
  img.src = name(i);
  slider.value = i;
  label.textContent = "frame " + (i + 1) + " / " + N;
}
function play() {
  if (timer !== null) { clearInterval(timer); timer = null; return; }
  if (i >= N - 1) { show(0); }
  timer = setInterval(function () {
    if (i >= N - 1) { clearInterval(timer); timer = null; } else { show(i + 1); }
  }, 400);
}
document.getElementById("first").onclick = function () { show(0); };
document.getElementById("prev").onclick = function () { show(i - 1); };
document.getElementById("next").onclick = function () { show(i + 1); };
document.getElementById("last").onclick = function () { show(N - 1); };
document.getElementById("play").onclick = play;
slider.oninput = function () { show(Number(slider.value)); };
document.addEventListener("keydown", function (e) {
  if (e.key === "ArrowLeft") { show(i - 1); }
  else if (e.key === "ArrowRight") { show(i + 1); }
  else if (e.key === "Home") { show(0); }
  else if (e.key === "End") { show(N - 1); }
  else if (e.key === " ") { e.preventDefault(); play(); }
});
show(0);
</script>
</body>
</html>
