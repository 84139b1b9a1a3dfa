element_out_of_order.xml:12: <origin> must come before <limit> in <joint>
