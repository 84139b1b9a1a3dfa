stream_copy_name_taken.xml:14: copy 'part.1' of the stream has the name of the obstacle at line 16
