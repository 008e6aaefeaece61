/* comment
