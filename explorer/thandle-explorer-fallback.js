// On a page opened from disk (file://) browsers refuse the explorer's ES module: once the
// page has loaded without it, load the same code as one classic script
// (thandle-explorer-classic.js, which tools/write_explorer_data.py writes beside it).
window.addEventListener("load", function () {
  if (window.thandleExplorer) return;
  var module = document.querySelector('script[type="module"][src*="thandle-explorer.mjs"]');
  if (!module) return;
  var script = document.createElement("script");
  script.src = module.src.replace(/thandle-explorer[.]mjs([?].*)?$/, "thandle-explorer-classic.js");
  document.head.appendChild(script);
});
