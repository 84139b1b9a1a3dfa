utf16_scene.xml:1: UTF-16 is not supported; save the file as UTF-8
