kinema_module(kinema_analysis Kinema::Analysis
    posefeatures.h posefeatures.cpp
    posedistance.h posedistance.cpp
    reconstruction.h reconstruction.cpp
    keyposeextractor.h keyposeextractor.cpp
    kmeans.h kmeans.cpp
    random.h
    posesimilarity.h posesimilarity.cpp
    intervalsearch.h intervalsearch.cpp
    periodicity.h periodicity.cpp
    timewarp.h timewarp.cpp
    movementspan.h movementspan.cpp
)
target_link_libraries(kinema_analysis PUBLIC Kinema::Motion)
