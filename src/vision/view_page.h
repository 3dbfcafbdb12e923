#pragma once
// The live view's own page (view_page.html, built in): served at GET / by
// `swoop vision --view`, it speaks the Foxglove WebSocket protocol to the same
// port and shows the overlay, the target and the status, for anyone without
// Foxglove or Lichtblick.

namespace swoop {

extern const char kViewPageHtml[];

}  // namespace swoop
