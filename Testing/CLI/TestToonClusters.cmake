# toon-clusters from the outside: exit codes, one-line messages, nothing half-written.
# Run with -DTOOL=... -DMESH_DIR=... -DWORK_DIR=...
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

include("${CMAKE_CURRENT_LIST_DIR}/CliTestHelpers.cmake")

# The built-in default.
run_tool(default 0 "sphere: 2562 points, 2562 shaded, 1 clusters")
if (NOT EXISTS "${WORK_DIR}/toon-clusters.vtp")
  message(FATAL_ERROR "default: toon-clusters.vtp was not written")
endif ()
run_tool(help 0 "--sample-fraction F" --help)
run_tool(projectors 0 "projector" --up minrect --projection perspective)
run_tool(bad-up 2 "--up must be" --up sideways)
run_tool(real-mesh 0 "clusters" "${MESH_DIR}/elephant.off" --out elephant.vtp)
run_tool(randomized 0 "shaded" "${MESH_DIR}/cow.off" --search randomized
  --sample-fraction 0.1 --out cow.vtp)
file(READ "${WORK_DIR}/elephant.vtp" vtp LIMIT 200)
string(FIND "${vtp}" "VTKFile" is_vtp)
if (is_vtp EQUAL -1)
  message(FATAL_ERROR "elephant.vtp is not a VTK XML file")
endif ()
# Its own output (appended raw data) reads back with any expat, same clusters.
run_tool(reread-vtp 0 "clusters" "${WORK_DIR}/elephant.vtp" --out elephant-again.vtp)

# Errors: one line naming the problem, exit code 2.
run_tool(missing 2 "no-such-mesh.off: cannot open" "${WORK_DIR}/no-such-mesh.off")
file(WRITE "${WORK_DIR}/noface.off" "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n")
run_tool(no-faces 2 "the mesh has no faces" "${WORK_DIR}/noface.off")
file(WRITE "${WORK_DIR}/broken.off" "OFF\n3 1 0\n0 0 0\n1 0 0\n")
run_tool(broken 2 "broken.off: the header promises" "${WORK_DIR}/broken.off")
file(WRITE "${WORK_DIR}/mesh.xyz" "0 0 0\n")
run_tool(unknown-format 2 "unknown mesh format '.xyz'" "${WORK_DIR}/mesh.xyz")
run_tool(unknown-option 2 "unknown option or extra argument '--frobnicate'" --frobnicate)
run_tool(bad-thresholds 2 "--thresholds must be" --thresholds 1.0,0.5)
run_tool(bad-fraction 2 "--sample-fraction must be" --sample-fraction 0)
run_tool(bad-search 2 "--search must be" --search fast)
run_tool(missing-value 2 "--up needs a value" --up)
run_tool(exact 0 "clusters" "${MESH_DIR}/knot1.off" --search exact --out knot.vtp)
run_tool(unwritable 2 "cannot write" --out "${WORK_DIR}/no/such/dir/out.vtp")
file(GLOB leftovers "${WORK_DIR}/no/such/dir/*" "${WORK_DIR}/*.part")
if (leftovers)
  message(FATAL_ERROR "half-written files left: ${leftovers}")
endif ()
