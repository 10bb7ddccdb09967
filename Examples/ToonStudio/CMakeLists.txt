# ToonStudio: a branded ParaView client that loads the ToonHighlights plugin at start (from
# beside its executable, see ToonStudioWindow.cxx).
find_package(Qt5 REQUIRED COMPONENTS Widgets)
set(CMAKE_AUTOMOC ON)
paraview_client_add(
  NAME toonstudio
  VERSION "${PROJECT_VERSION}"
  SOURCES ToonStudioWindow.cxx ToonStudioWindow.h
  MAIN_WINDOW_CLASS ToonStudioWindow
  MAIN_WINDOW_INCLUDE ToonStudioWindow.h
  APPLICATION_NAME ToonStudio
  ORGANIZATION ToonHighlights
  TITLE "ToonStudio"
  RUNTIME_DESTINATION bin
  LIBRARY_DESTINATION lib)
# Every library whose classes the window uses, named (the sanitized build needs their
# typeinfo at link time).
target_link_libraries(toonstudio PRIVATE
  ParaView::pqApplicationComponents ParaView::pqComponents ParaView::pqCore
  ParaView::RemotingViews ParaView::RemotingServerManager ParaView::RemotingSettings
  ParaView::RemotingCore ParaView::RemotingClientServerStream Qt5::Widgets)
# pqToonSettlingQuery.h (header only): how the plugin's client behaviour asks whether the
# patterns settle, so that the window screenshot waits for them.
target_include_directories(toonstudio PRIVATE "${PROJECT_SOURCE_DIR}/Plugin/Client")
add_dependencies(toonstudio ToonHighlights)
