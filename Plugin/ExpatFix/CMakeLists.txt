# libToonExpatFix.so: preloaded, ParaView's own XML readers (and RedistributeDataSet's
# transfers between ranks) work with Debian 12's expat (see toon_expat_fix.c).
add_library(ToonExpatFix MODULE toon_expat_fix.c)
target_link_libraries(ToonExpatFix PRIVATE ${CMAKE_DL_LIBS})
# RTLD_NEXT
target_compile_definitions(ToonExpatFix PRIVATE _GNU_SOURCE)
set_target_properties(ToonExpatFix PROPERTIES PREFIX "lib" C_VISIBILITY_PRESET default)
install(TARGETS ToonExpatFix LIBRARY DESTINATION lib)
