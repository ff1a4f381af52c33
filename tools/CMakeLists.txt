add_subdirectory(mav)
