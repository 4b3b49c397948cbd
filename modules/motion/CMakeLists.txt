kinema_module(kinema_motion Kinema::Motion
    rotation.h rotation.cpp
    jointmask.h
    skeleton.h skeleton.cpp
    jointroles.h jointroles.cpp
    intern/jointnames.h intern/jointnames.cpp
    intern/skeletontopology.h
    pose.h
    motion.h motion.cpp
    forwardkinematics.h forwardkinematics.cpp
    spline.h spline.cpp
    quaternionspline.h quaternionspline.cpp
    displacementcurve.h displacementcurve.cpp
    jointlimits.h jointlimits.cpp
    resample.h resample.cpp
)
target_link_libraries(kinema_motion PUBLIC Eigen3::Eigen Kinema::Runtime)
