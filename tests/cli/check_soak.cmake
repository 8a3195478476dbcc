# Reads the soak run's frame statistics (-DSTATS=...): the engine's device memory blocks at the
# last frame are those after the warm-up (nothing piles up over ~2,000 frames of resizing,
# sketching, hovering and placing), and the run was that long. The resident memory figures
# are printed, not judged (docs/performance.md, "The studio": they grow with the undo history).
file(READ "${STATS}" text)
string(JSON frames GET "${text}" frames)
string(JSON warm GET "${text}" memory device_blocks_after_warm_up)
string(JSON last GET "${text}" memory device_blocks_at_end)
string(JSON rss_warm GET "${text}" memory resident_mb_after_warm_up)
string(JSON rss_end GET "${text}" memory resident_mb_at_end)
string(JSON steps GET "${text}" memory steps)
message(STATUS "${frames} frames measured; device memory blocks ${warm} after the warm-up, ${last} at the end; resident ${rss_warm} MB -> ${rss_end} MB over ${steps} session steps")
if(frames LESS 1800)
  message(FATAL_ERROR "${STATS}: only ${frames} frames measured (the soak runs about 2,000)")
endif()
if(NOT warm EQUAL last)
  message(FATAL_ERROR "${STATS}: device memory blocks went from ${warm} after the warm-up to ${last} at the end")
endif()
