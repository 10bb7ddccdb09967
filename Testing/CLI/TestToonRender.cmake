# toon-render from the outside: every option family, errors (exit code 2, one line, nothing
# half-written), the orbit's frames and contact sheet, and determinism.
# Run with -DTOOL=... -DMESH_DIR=... -DWORK_DIR=...
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

include("${CMAKE_CURRENT_LIST_DIR}/CliTestHelpers.cmake")

function(expect_png file width height)
  if (NOT EXISTS "${WORK_DIR}/${file}")
    message(FATAL_ERROR "${file} was not written")
  endif ()
  # PNG signature, then the IHDR chunk: width and height as big-endian 32-bit integers.
  file(READ "${WORK_DIR}/${file}" header LIMIT 24 HEX)
  string(SUBSTRING "${header}" 0 16 signature)
  string(SUBSTRING "${header}" 32 8 w)
  string(SUBSTRING "${header}" 40 8 h)
  math(EXPR w "0x${w}")
  math(EXPR h "0x${h}")
  if (NOT signature STREQUAL "89504e470d0a1a0a" OR NOT w EQUAL width OR NOT h EQUAL height)
    message(FATAL_ERROR "${file}: not a ${width}x${height} PNG (${signature} ${w}x${h})")
  endif ()
endfunction()

# The default scene and every option family.
run_tool(default 0 "wrote toon.png")
expect_png(toon.png 600 600)
run_tool(help 0 "--light-orbit N" --help)
run_tool(look 0 "wrote look.png" "${MESH_DIR}/cow.off" --out look.png --size 320x240
  --pattern ring --tones 4 --light 1,1,1 --light 0,0,5,1 --camera 30,10,1.2
  --thresholds 0.4,0.85 --material 0.1,0.6,0.6,20 --mask fragment --outline)
expect_png(look.png 320 240)
run_tool(method 0 "clusters" "${MESH_DIR}/elephant.off" --out method.png --size 200x200
  --search randomized --sample-fraction 0.1 --up curvature --stats)
run_tool(stats 0 "last frame: clusters" --stats --out stats.png --size 100x100)
# Huge pages: where the kernel gives them on request, toon-render runs itself again with
# glibc's huge-page tunable, unless the user set GLIBC_TUNABLES or TOONHIGHLIGHTS_HUGE_PAGES=0.
function(expect_tunables name expected)
  execute_process(COMMAND "${CMAKE_COMMAND}" -E env --unset=GLIBC_TUNABLES
    --unset=TOONHIGHLIGHTS_HUGE_PAGES ${ARGN} "${TOOL}" --stats --out tunables.png --size 64x64
    WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(FIND "${out}" "memory: GLIBC_TUNABLES ${expected}\n" found)
  if (NOT rc EQUAL 0 OR found EQUAL -1)
    message(FATAL_ERROR "${name}: expected 'memory: GLIBC_TUNABLES ${expected}'\n${out}\n${err}")
  endif ()
  message(STATUS "${name}: ok")
endfunction()
set(thp_modes "")
if (EXISTS "/sys/kernel/mm/transparent_hugepage/enabled")
  file(READ "/sys/kernel/mm/transparent_hugepage/enabled" thp_modes)
endif ()
if (thp_modes MATCHES "\\[madvise\\]")
  expect_tunables(huge-pages "=glibc.malloc.hugetlb=1")
else ()
  expect_tunables(huge-pages-not-asked "unset") # always or never: nothing to ask for
endif ()
expect_tunables(huge-pages-off "unset" TOONHIGHLIGHTS_HUGE_PAGES=0)
expect_tunables(huge-pages-user "=glibc.malloc.hugetlb=0" GLIBC_TUNABLES=glibc.malloc.hugetlb=0)
# The pattern fits: the paper's (cover, clipped) and the default (contain, whole) differ on
# a real mesh's thin highlights; the screen and world sizes run.
run_tool(fit-cover 0 "wrote" "${MESH_DIR}/elephant.off" --fit cover --clip-pattern
  --out fit-cover.png --size 200x200)
run_tool(fit-contain 0 "wrote" "${MESH_DIR}/elephant.off" --out fit-contain.png --size 200x200)
file(SHA256 "${WORK_DIR}/fit-cover.png" hash_cover)
file(SHA256 "${WORK_DIR}/fit-contain.png" hash_contain)
if (hash_cover STREQUAL hash_contain)
  message(FATAL_ERROR "--fit cover --clip-pattern changed nothing")
endif ()
run_tool(fit-screen 0 "wrote" --fit screen --pattern-size 20 --out fit-screen.png
  --size 100x100)
run_tool(fit-world 0 "wrote" --fit world --pattern-size 0.3 --out fit-world.png --size 100x100)
# Abstraction: one pattern at most, from the strongest highlight.
run_tool(abstraction 0 "wrote" "${MESH_DIR}/cow.off" --max-patterns 1 --min-cluster 3
  --pattern-spacing 2 --min-pattern-size 30 --view-facing 0.5 --softness 0.5 --out abstraction.png
  --size 160x160)
# The rest of the abstraction and the artist's controls: each changes the picture.
# (The split on the knot: the cow's highlights are too short for it.)
run_tool(controls-plain-cow 0 "wrote" "${MESH_DIR}/cow.off" --out controls-plain-cow.png
  --size 160x160)
run_tool(controls-plain-knot1 0 "wrote" "${MESH_DIR}/knot1.off" --out controls-plain-knot1.png
  --size 240x240)
foreach (control IN ITEMS "knot1;split;4,1.5" "cow;smooth-normals;3" "cow;merge;0.3"
    "cow;min-cluster-area;800" "cow;min-support;0" "cow;support-shift;0"
    "cow;pattern-offset;0.5,0" "cow;pattern-rotate;36" "cow;pattern-scale;1.5,0.7"
    "cow;pattern-squash;0.4")
  list(GET control 0 mesh)
  list(GET control 1 name)
  list(GET control 2 value)
  set(size 160x160)
  if (mesh STREQUAL "knot1")
    set(size 240x240) # the knot's highlights hold a split pattern from this size on
  endif ()
  run_tool(controls-${name} 0 "wrote" "${MESH_DIR}/${mesh}.off" --${name} ${value}
    --out controls-${name}.png --size ${size})
  file(SHA256 "${WORK_DIR}/controls-plain-${mesh}.png" hash_plain)
  file(SHA256 "${WORK_DIR}/controls-${name}.png" hash_control)
  if (hash_plain STREQUAL hash_control)
    message(FATAL_ERROR "--${name} ${value} changed nothing")
  endif ()
endforeach ()
run_tool(exact 0 "wrote exact.png" "${MESH_DIR}/fandisk.off" --search exact --out exact.png
  --size 100x100)

# Two runs with the same arguments give the same image, byte for byte.
run_tool(again1 0 "wrote" "${MESH_DIR}/bunny00.off" --out a.png --size 200x200 --pattern dots)
run_tool(again2 0 "wrote" "${MESH_DIR}/bunny00.off" --out b.png --size 200x200 --pattern dots)
file(SHA256 "${WORK_DIR}/a.png" hash_a)
file(SHA256 "${WORK_DIR}/b.png" hash_b)
if (NOT hash_a STREQUAL hash_b)
  message(FATAL_ERROR "two identical runs gave different images")
endif ()

# An orbit: N frames, a contact sheet of 8 x ceil(N/8) thumbnails a quarter of the size.
run_tool(orbit 0 "10 frames in orbit" --orbit 10 --out-dir orbit --size 160x160)
file(GLOB frames "${WORK_DIR}/orbit/frame-*.png")
list(LENGTH frames count)
if (NOT count EQUAL 10)
  message(FATAL_ERROR "orbit: ${count} frames instead of 10")
endif ()
expect_png(orbit/contact-sheet.png 320 80)
run_tool(light-orbit 0 "4 frames in lights" --light-orbit 4 --out-dir lights --size 64x64)
expect_png(lights/contact-sheet.png 64 16)
# With and without tracking: the second run's frames under no-tracking/, and a comparison
# sheet with twice the rows; a small step makes the two runs differ (coherence smooths them).
run_tool(compare 0 "comparison" "${MESH_DIR}/bunny00.off" --orbit 6 --step 2 --compare
  --out-dir compare --size 160x160)
file(GLOB plain_frames "${WORK_DIR}/compare/no-tracking/frame-*.png")
list(LENGTH plain_frames plain_count)
if (NOT plain_count EQUAL 6)
  message(FATAL_ERROR "compare: ${plain_count} frames without tracking instead of 6")
endif ()
expect_png(compare/contact-sheet.png 240 40)
expect_png(compare/compare-sheet.png 240 80)
file(SHA256 "${WORK_DIR}/compare/frame-0000.png" first_tracked)
file(SHA256 "${WORK_DIR}/compare/no-tracking/frame-0000.png" first_plain)
if (NOT first_tracked STREQUAL first_plain)
  message(FATAL_ERROR "compare: the first frames differ (the first execution must be the same)")
endif ()
file(SHA256 "${WORK_DIR}/compare/frame-0005.png" last_tracked)
file(SHA256 "${WORK_DIR}/compare/no-tracking/frame-0005.png" last_plain)
if (last_tracked STREQUAL last_plain)
  message(FATAL_ERROR "compare: tracking changed nothing over six frames")
endif ()
run_tool(no-tracking 0 "3 frames in plain" --orbit 3 --no-tracking --out-dir plain --size 64x64)

# Errors: one line naming the problem, exit code 2, nothing written.
run_tool(missing 2 "no-such.off: cannot open" "${WORK_DIR}/no-such.off" --out missing.png)
file(WRITE "${WORK_DIR}/noface.off" "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n")
run_tool(no-faces 2 "the mesh has no faces" "${WORK_DIR}/noface.off" --out noface.png)
run_tool(unknown 2 "unknown option or extra argument '--sparkle'" --sparkle)
run_tool(bad-size 2 "--size must be WxH" --size 10)
run_tool(bad-tones 2 "--tones must be" --tones 40)
run_tool(bad-light 2 "--light must be" --light 1,2)
run_tool(bad-camera 2 "--camera must be" --camera 1,2,0)
run_tool(bad-thresholds 2 "--thresholds must be" --thresholds 0.9,0.5)
run_tool(bad-material 2 "--material must be" --material 0.1,-0.7,0.5,30)
run_tool(bad-mask 2 "--mask must be" --mask pixel)
run_tool(bad-search 2 "--search must be" --search quick)
run_tool(bad-fraction 2 "--sample-fraction must be" --sample-fraction 2)
run_tool(bad-up 2 "--up must be" --up down)
run_tool(bad-fit 2 "--fit must be" --fit stretch)
run_tool(bad-pattern-size 2 "--pattern-size must be" --pattern-size -3)
run_tool(bad-min-pattern 2 "--min-pattern-size must be" --min-pattern-size -1)
run_tool(bad-facing 2 "--view-facing must be" --view-facing 2)
run_tool(bad-min-cluster 2 "--min-cluster must be" --min-cluster 0)
run_tool(bad-max-patterns 2 "--max-patterns must be" --max-patterns 1.5)
run_tool(bad-spacing 2 "--pattern-spacing must be" --pattern-spacing -1)
run_tool(bad-softness 2 "--softness must be" --softness 1.5)
run_tool(bad-min-support 2 "--min-support must be" --min-support 1.5)
run_tool(bad-support-shift 2 "--support-shift must be" --support-shift 0.5)
run_tool(bad-min-area 2 "--min-cluster-area must be" --min-cluster-area -2)
run_tool(bad-merge 2 "--merge must be" --merge x)
run_tool(bad-smooth 2 "--smooth-normals must be" --smooth-normals 33)
run_tool(bad-split 2 "--split must be" --split 0)
run_tool(bad-split-aspect 2 "--split must be" --split 3,0.5)
run_tool(bad-offset 2 "--pattern-offset must be" --pattern-offset 1)
run_tool(bad-rotate 2 "--pattern-rotate must be" --pattern-rotate inf)
run_tool(bad-scale 2 "--pattern-scale must be" --pattern-scale 1,0)
run_tool(bad-squash 2 "--pattern-squash must be" --pattern-squash 1)
run_tool(bad-orbit 2 "--orbit must be" --orbit 0)
run_tool(bad-pattern 2 "--pattern 'nope'" --pattern nope --out nope.png)
run_tool(video-alone 2 "--video needs --orbit" --video v.mp4)
run_tool(compare-alone 2 "--compare needs --orbit" --compare)
run_tool(compare-plain 2 "--compare already renders without tracking" --orbit 2 --compare
  --no-tracking)
run_tool(bad-step 2 "--step must be" --orbit 2 --step 0)
run_tool(step-alone 2 "--step needs --orbit" --step 2)
run_tool(missing-value 2 "--out needs a value" --size 64x64 --out)
run_tool(repeated-lights 0 "wrote" --light -1,1,2 --light 1,-1,2 --out lights.png --size 64x64)
run_tool(unwritable 2 "x.png: cannot write the file" --out "${WORK_DIR}/no/such/dir/x.png")
foreach (never missing.png noface.png nope.png v.mp4)
  if (EXISTS "${WORK_DIR}/${never}")
    message(FATAL_ERROR "${never} was written despite the error")
  endif ()
endforeach ()
file(GLOB_RECURSE leftovers "${WORK_DIR}/*.part*")
if (leftovers)
  message(FATAL_ERROR "half-written files left: ${leftovers}")
endif ()
