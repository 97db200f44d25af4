# A renderer of someone else's: builds the integration sample against an
# installed curvao through find_package, with nothing else of the project.
cmake_minimum_required(VERSION 3.20)
project(curvao_consumer LANGUAGES C)
find_package(curvao 0.1 REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
add_executable(consumer_sample ${SAMPLE_SOURCE})
target_link_libraries(consumer_sample PRIVATE curvao::curvao OpenGL::OpenGL OpenGL::EGL m)
