// Rotors: a formula or a table wider than its box (on a phone, mostly) is marked on
// the side where more of it lies; rotors.css fades that edge, so the box reads as one to
// scroll, not as a formula cut off. Marked again as the reader scrolls it, on a resize, and
// once MathJax has typeset the page (typesetting changes the widths).
(function () {
  "use strict";
  var BOXES = "mjx-container, .pst-scrollable-table-container";

  function mark(box) {
    // only a box that scrolls (inline math does on a phone alone). For a formula the width
    // is its typeset box's, not the scroll width, which counts the overhang of a slanted
    // glyph; a few pixels are still rounding, not a hidden part.
    var scrolls = /auto|scroll/.test(getComputedStyle(box).overflowX);
    var math = box.tagName === "MJX-CONTAINER" ? box.querySelector("mjx-math") : null;
    var wide = math ? math.getBoundingClientRect().width : box.scrollWidth;
    var hidden = scrolls ? wide - box.clientWidth : 0;
    box.classList.toggle("rotors-more-right", hidden > 4 && box.scrollLeft < hidden - 2);
    box.classList.toggle("rotors-more-left", hidden > 4 && box.scrollLeft > 2);
  }

  function markAll() {
    document.querySelectorAll(BOXES).forEach(mark);
  }

  document.addEventListener("scroll", function (event) {
    var box = event.target;
    if (box instanceof Element && box.matches(BOXES)) {
      mark(box);
    }
  }, true);
  window.addEventListener("resize", markAll);
  window.addEventListener("load", function () {
    markAll();
    if (window.MathJax && MathJax.startup && MathJax.startup.promise) {
      MathJax.startup.promise.then(markAll);
    }
  });
})();
