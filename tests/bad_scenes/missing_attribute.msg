missing_attribute.xml:7: <box> needs attribute 'size'
