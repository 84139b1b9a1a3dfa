wrong_vector_length.xml:7: <box> attribute xyz="0.25 0": needs 3 numbers, found 2
