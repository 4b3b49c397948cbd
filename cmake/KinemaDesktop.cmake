# What a desktop needs to show, launch and associate Kinema: the .desktop
# entry, AppStream metadata, the icon and the MIME types of the files it opens.
# One reverse-DNS id names them all, as the desktop-entry and AppStream
# specifications ask, so software centres tie them together.
set(KINEMA_APP_ID org.kinema.Kinema)
set(kinema_resources ${PROJECT_SOURCE_DIR}/resources)

install(FILES ${kinema_resources}/${KINEMA_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${kinema_resources}/${KINEMA_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${kinema_resources}/${KINEMA_APP_ID}.mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
    RENAME ${KINEMA_APP_ID}.xml)
install(FILES ${kinema_resources}/icons/${KINEMA_APP_ID}.svg
    DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
# The PNGs are rendered from the SVG and committed (rsvg-convert -w N -h N),
# so a build needs no SVG renderer.
foreach(size 48 128 256)
    install(FILES ${kinema_resources}/icons/${size}/${KINEMA_APP_ID}.png
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
endforeach()
